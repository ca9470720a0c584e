// The skinned mesh's vertex shader (the lab's GPU skinner, questions 7-10), plus the inputs
// of the display modes. render::ShaderProgram prepends "#version 330 core", the variant's
// #defines and shaders/skinning.glsl:
//   SKIN_IN_SHADER   deform here with the method skinning.glsl defines (SEED_SKINNING,
//                    PALETTE_SKINNING, DQ_SKINNING: render/gpu_methods.h)
//   otherwise        positions and normals come already deformed, from a CPU backend or a
//                    compute skinner (shaders/skinner.comp), as attributes 8 and 9.
//   MODE_WEIGHTS, MODE_DOMINANT, MODE_INFLUENCES, MODE_WEIGHT_ERROR  overlay inputs.
//   MODE_SCALAR      a caller's per-vertex value, attribute 11 (its own buffer, every path)
// Attribute locations match render/mesh_buffers.h.

layout(location = 0) in uvec4 a_joints;
layout(location = 1) in vec4 a_weights;
layout(location = 2) in vec3 a_local0;
layout(location = 3) in vec3 a_local1;
layout(location = 4) in vec3 a_local2;
layout(location = 5) in vec3 a_local3;
layout(location = 6) in vec2 a_uv;
layout(location = 7) in vec3 a_bindNormal;
#ifdef SKIN_IN_SHADER
layout(location = 10) in vec3 a_bindPosition;
#else
layout(location = 8) in vec3 a_position;
layout(location = 9) in vec3 a_normal;
#endif
#ifdef MODE_SCALAR
layout(location = 11) in float a_scalar;
#endif

uniform mat4 u_viewProj;
uniform int u_joint;  // MODE_WEIGHTS: the joint whose weights are shown
#ifdef MODE_DOMINANT
// render::jointColors() of the first joints (kJointColorTableSize); past them, a hue by index.
uniform vec3 u_jointColors[128];
uniform int u_jointColorCount;
#endif

out vec3 tf_position;  // world position (also captured by transform feedback)
out vec3 tf_normal;    // world normal (captured too); unit from the GPU paths, any length from a CPU backend (the fragment shader normalises)
out vec2 v_uv;
out float v_weight;    // MODE_WEIGHTS
out vec3 v_color;      // MODE_DOMINANT / MODE_INFLUENCES: per-vertex colour
out float v_error;     // MODE_WEIGHT_ERROR: |sum of weights - 1|
out float v_scalar;    // MODE_SCALAR: interpolated, mapped per fragment

vec3 hsv2rgb(float h, float s, float v) {
    vec3 k = clamp(abs(fract(vec3(h) + vec3(1.0, 2.0 / 3.0, 1.0 / 3.0)) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
    return v * mix(vec3(1.0), k, s);
}

// Overlay inputs (render/color_ramps.h has the CPU twins of these colours).
void overlayInputs() {
    float w[4] = float[4](a_weights.x, a_weights.y, a_weights.z, a_weights.w);
    uint jt[4] = uint[4](a_joints.x, a_joints.y, a_joints.z, a_joints.w);
    v_weight = 0.0;
    int best = 0;
    int count = 0;
    for (int k = 0; k < 4; ++k) {
        if (int(jt[k]) == u_joint && w[k] > 0.0) v_weight += w[k];
        if (w[k] > w[best]) best = k;  // first slot wins ties, as SkinnedMesh::dominantSlot()
        if (w[k] > 0.0) ++count;
    }
    v_error = abs(a_weights.x + a_weights.y + a_weights.z + a_weights.w - 1.0);
#if defined(MODE_DOMINANT)
    int joint = int(jt[best]);
    v_color = joint < u_jointColorCount ? u_jointColors[joint]
                                        : hsv2rgb(fract(float(joint) * 0.618034), 0.65, 0.95);
#elif defined(MODE_INFLUENCES)
    vec3 palette[5] = vec3[5](vec3(0.1), vec3(0.26, 0.46, 0.86), vec3(0.30, 0.74, 0.36),
                              vec3(0.96, 0.70, 0.20), vec3(0.86, 0.22, 0.20));
    v_color = palette[count];
#else
    v_color = vec3(1.0);
#endif
}

void main() {
#ifdef SKIN_IN_SHADER
    vec3 local[4] = vec3[4](a_local0, a_local1, a_local2, a_local3);
    skinVertex(a_joints, a_weights, local, a_bindPosition, a_bindNormal, tf_position, tf_normal);
#else
    tf_position = a_position;
    tf_normal = a_normal;
#endif
    v_uv = a_uv;
#if defined(MODE_WEIGHTS) || defined(MODE_DOMINANT) || defined(MODE_INFLUENCES) || defined(MODE_WEIGHT_ERROR)
    overlayInputs();  // only where used: llvmpipe shades vertices on the CPU
#else
    v_weight = 0.0;
    v_color = vec3(1.0);
    v_error = 0.0;
#endif
#ifdef MODE_SCALAR
    v_scalar = a_scalar;
#else
    v_scalar = 0.0;
#endif
    gl_Position = u_viewProj * vec4(tf_position, 1.0);
}
