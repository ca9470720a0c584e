// Skinning in a compute shader (gpu-lbs-compute, gpu-dqs-compute; OpenGL 4.3).
//
// One invocation per vertex runs the method of shaders/skinning.glsl (PALETTE_SKINNING or
// DQ_SKINNING, from the Joints block: the core module's per-joint data as it is) on the bind
// position and normal, and writes the deformed position and normal into the buffer the draw
// then reads as vertex attributes 8 and 9 (render/mesh_buffers.h: all positions, then all
// normals, 3 floats each), so nothing goes through the CPU. render::ComputeSkinner
// dispatches it and issues the memory barrier the consumer needs.
//
// render::ShaderProgram prepends "#version 430 core", the #defines and skinning.glsl:
//   the method's define, MAX_JOINTS N, JOINT_VEC4S K (as in skinner.vert)
//   LOCAL_SIZE N   invocations per work group

layout(local_size_x = LOCAL_SIZE) in;

// One vertex of the bind pose (render/compute_skinner.cpp packs it; std430, 64 bytes).
struct BindVertex {
    vec4 position;  // xyz
    vec4 normal;    // xyz
    uvec4 joints;
    vec4 weights;
};

layout(std430, binding = 0) readonly buffer BindVertices {
    BindVertex u_vertices[];
};

layout(std430, binding = 1) writeonly buffer Deformed {
    float u_deformed[];  // u_vertexCount * 3 positions, then u_vertexCount * 3 normals
};

uniform uint u_vertexCount;
uniform int u_withNormals;  // 0: positions only

void main() {
    uint v = gl_GlobalInvocationID.x;
    if (v >= u_vertexCount) return;
    BindVertex b = u_vertices[v];
    vec3 unusedLocal[4] = vec3[4](vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0));
    vec3 y, n;
    skinVertex(b.joints, b.weights, unusedLocal, b.position.xyz, b.normal.xyz, y, n);
    uint o = 3u * v;
    u_deformed[o] = y.x;
    u_deformed[o + 1u] = y.y;
    u_deformed[o + 2u] = y.z;
    if (u_withNormals == 0) return;
    uint on = 3u * (u_vertexCount + v);
    u_deformed[on] = n.x;
    u_deformed[on + 1u] = n.y;
    u_deformed[on + 2u] = n.z;
}
