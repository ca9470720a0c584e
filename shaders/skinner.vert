// The lab's GPU skinner (questions 7-10), plus the inputs of the display modes.
//
// render::ShaderProgram prepends "#version 330 core" and the variant's #defines:
//   GPU_SKINNING     deform here with the seed formula  y = sum_k w_k (p_jk + q_jk x_k),
//                    normals n = normalize(sum_k w_k (d_jk n_bind)), d_j = q_j conj(q_bind_j)
//                    (core/skinning_job.h).
//   PALETTE_SKINNING deform here with per-joint matrices M_j = pose_j * inverse(bind_j)
//                    (render/matrix_palette.h): M = sum_k w_k M_jk, y = M (x_bind, 1),
//                    n = normalize(mat3(M) n_bind) (gpu-lbs-palette).
//   neither          positions and normals come already deformed, from a CPU backend or
//                    the compute skinner (shaders/skinner.comp), as attributes 8 and 9.
//   MAX_JOINTS N     size of the Joints / Palette block; with GPU_ or PALETTE_SKINNING.
//   MODE_WEIGHTS, MODE_DOMINANT, MODE_INFLUENCES, MODE_WEIGHT_ERROR  overlay inputs.
// Attribute locations match render/mesh_buffers.h.

layout(location = 0) in uvec4 a_joints;
layout(location = 1) in vec4 a_weights;
layout(location = 2) in vec3 a_local0;
layout(location = 3) in vec3 a_local1;
layout(location = 4) in vec3 a_local2;
layout(location = 5) in vec3 a_local3;
layout(location = 6) in vec2 a_uv;
layout(location = 7) in vec3 a_bindNormal;
#if !defined(GPU_SKINNING) && !defined(PALETTE_SKINNING)
layout(location = 8) in vec3 a_position;
layout(location = 9) in vec3 a_normal;
#endif
#ifdef PALETTE_SKINNING
layout(location = 10) in vec3 a_bindPosition;
#endif

#ifdef GPU_SKINNING
layout(std140) uniform Joints {
    vec4 u_jointPos[MAX_JOINTS];   // xyz: posed world position
    vec4 u_jointRot[MAX_JOINTS];   // posed world orientation, (x, y, z, w)
    vec4 u_normalRot[MAX_JOINTS];  // q_j * conj(q_bind_j)
};
#endif

#ifdef PALETTE_SKINNING
layout(std140) uniform Palette {
    vec4 u_palette[3 * MAX_JOINTS];  // joint j: rows 3j, 3j+1, 3j+2 of its 3x4 matrix
};
#endif

uniform mat4 u_viewProj;
uniform int u_joint;  // MODE_WEIGHTS: the joint whose weights are shown

out vec3 tf_position;  // world position (also captured by transform feedback)
out vec3 tf_normal;    // world normal, unit length (captured too)
out vec2 v_uv;
out float v_weight;    // MODE_WEIGHTS
out vec3 v_color;      // MODE_DOMINANT / MODE_INFLUENCES: per-vertex colour
out float v_error;     // MODE_WEIGHT_ERROR: |sum of weights - 1|

// q p q* for a unit quaternion q = (v, w) and a point p (the lab's question 8). Expanding
// the Hamilton products gives p + 2w (v x p) + 2 v x (v x p): two cross products, the same
// arithmetic as core::applyRotation(), so GPU and CPU agree to float rounding.
vec3 applyRotation(vec4 q, vec3 p) {
    vec3 t = 2.0 * cross(q.xyz, p);
    return p + q.w * t + cross(q.xyz, t);
}

#ifdef GPU_SKINNING
// One influence slot's contribution; zero-weight slots (padding) add exactly zero.
void accumulate(uint joint, float w, vec3 local, inout vec3 y, inout vec3 n) {
    int j = int(joint);
    y += w * (u_jointPos[j].xyz + applyRotation(u_jointRot[j], local));
    n += w * applyRotation(u_normalRot[j], a_bindNormal);
}
#endif

#ifdef PALETTE_SKINNING
// Adds w times joint `joint`'s matrix rows to the blend; zero-weight slots add zero.
void blendRows(uint joint, float w, inout vec4 r0, inout vec4 r1, inout vec4 r2) {
    int b = 3 * int(joint);
    r0 += w * u_palette[b];
    r1 += w * u_palette[b + 1];
    r2 += w * u_palette[b + 2];
}
#endif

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
    v_color = hsv2rgb(fract(float(jt[best]) * 0.618034), 0.65, 0.95);
#elif defined(MODE_INFLUENCES)
    vec3 palette[5] = vec3[5](vec3(0.1), vec3(0.26, 0.46, 0.86), vec3(0.30, 0.74, 0.36),
                              vec3(0.96, 0.70, 0.20), vec3(0.86, 0.22, 0.20));
    v_color = palette[count];
#else
    v_color = vec3(1.0);
#endif
}

void main() {
#ifdef GPU_SKINNING
    vec3 y = vec3(0.0);
    vec3 n = vec3(0.0);
    accumulate(a_joints.x, a_weights.x, a_local0, y, n);
    accumulate(a_joints.y, a_weights.y, a_local1, y, n);
    accumulate(a_joints.z, a_weights.z, a_local2, y, n);
    accumulate(a_joints.w, a_weights.w, a_local3, y, n);
    // Same fallback as the CPU job: a degenerate blend keeps the bind normal.
    tf_normal = dot(n, n) > 1e-30 ? normalize(n) : a_bindNormal;
    tf_position = y;
#elif defined(PALETTE_SKINNING)
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
    blendRows(a_joints.x, a_weights.x, r0, r1, r2);
    blendRows(a_joints.y, a_weights.y, r0, r1, r2);
    blendRows(a_joints.z, a_weights.z, r0, r1, r2);
    blendRows(a_joints.w, a_weights.w, r0, r1, r2);
    vec4 x = vec4(a_bindPosition, 1.0);
    tf_position = vec3(dot(r0, x), dot(r1, x), dot(r2, x));
    vec3 n = vec3(dot(r0.xyz, a_bindNormal), dot(r1.xyz, a_bindNormal), dot(r2.xyz, a_bindNormal));
    tf_normal = dot(n, n) > 1e-30 ? normalize(n) : a_bindNormal;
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
    gl_Position = u_viewProj * vec4(tf_position, 1.0);
}
