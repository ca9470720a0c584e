// Linear blend skinning in a compute shader (gpu-lbs-compute; OpenGL 4.3).
//
// Same arithmetic as skinner.vert's PALETTE_SKINNING: per-joint matrices
// M_j = pose_j * inverse(bind_j) (render/matrix_palette.h), blended by weight,
// y = M (x_bind, 1), n = normalize(mat3(M) n_bind). One invocation per vertex writes the
// deformed position and normal into the buffer the draw then reads as vertex attributes 8
// and 9 (render/mesh_buffers.h: all positions, then all normals, 3 floats each), so
// nothing goes through the CPU. render::ComputeSkinner dispatches it and issues the memory
// barrier the consumer needs.
//
// render::ShaderProgram prepends "#version 430 core" and:
//   MAX_JOINTS N   size of the Palette block (as in skinner.vert)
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

layout(std140, binding = 1) uniform Palette {
    vec4 u_palette[3 * MAX_JOINTS];  // joint j: rows 3j, 3j+1, 3j+2 of its 3x4 matrix
};

uniform uint u_vertexCount;
uniform int u_withNormals;  // 0: positions only

void blendRows(uint joint, float w, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
    int b = 3 * int(joint);
    r0 += w * u_palette[b];
    r1 += w * u_palette[b + 1];
    r2 += w * u_palette[b + 2];
}

void main() {
    uint v = gl_GlobalInvocationID.x;
    if (v >= u_vertexCount) return;
    BindVertex b = u_vertices[v];
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
    blendRows(b.joints.x, b.weights.x, r0, r1, r2);
    blendRows(b.joints.y, b.weights.y, r0, r1, r2);
    blendRows(b.joints.z, b.weights.z, r0, r1, r2);
    blendRows(b.joints.w, b.weights.w, r0, r1, r2);
    vec4 x = vec4(b.position.xyz, 1.0);
    uint o = 3u * v;
    u_deformed[o] = dot(r0, x);
    u_deformed[o + 1u] = dot(r1, x);
    u_deformed[o + 2u] = dot(r2, x);
    if (u_withNormals == 0) return;
    vec3 nb = b.normal.xyz;
    vec3 n = vec3(dot(r0.xyz, nb), dot(r1.xyz, nb), dot(r2.xyz, nb));
    n = dot(n, n) > 1e-30 ? normalize(n) : nb;  // a degenerate blend keeps the bind normal
    uint on = 3u * (u_vertexCount + v);
    u_deformed[on] = n.x;
    u_deformed[on + 1u] = n.y;
    u_deformed[on + 2u] = n.z;
}
