// The skinning methods on the GPU, shared by skinner.vert and skinner.comp (render/
// skinner_program.cpp and render/compute_skinner.cpp put this file before theirs). Each
// method is one #ifdef block defining
//     void skinVertex(uvec4 joints, vec4 weights, vec3 local[4], vec3 bindPosition,
//                     vec3 bindNormal, out vec3 position, out vec3 normal)
// from the per-joint data of its core module (core/skinning/), which render::JointBlock
// uploads as it is into the Joints block: JOINT_VEC4S vec4 per joint.
//   SEED_SKINNING     core/skinning/seed_form.h: [p | q | d], the lab's formula
//   PALETTE_SKINNING  core/skinning/lbs_palette.h: the column-major 4x4 pose * inverse(bind)
//   DQ_SKINNING       core/skinning/dqs.h: [real | dual | A rows | pad] dual quaternions and
//                     the bind-space stretch
//   MAX_JOINTS N, JOINT_VEC4S K  the block's size
// local[] is only read by the seed formula; the others transform bind positions.

layout(std140) uniform Joints {
    vec4 u_joints[JOINT_VEC4S * MAX_JOINTS];
};

// q p q* for a unit quaternion q = (v, w) and a point p (the lab's question 8). Expanding
// the Hamilton products gives p + 2w (v x p) + 2 v x (v x p): two cross products, the same
// arithmetic as core::applyRotation(), so GPU and CPU agree to float rounding.
vec3 applyRotation(vec4 q, vec3 p) {
    vec3 t = 2.0 * cross(q.xyz, p);
    return p + q.w * t + cross(q.xyz, t);
}

// A degenerate blend keeps the bind normal (as the CPU backends do).
vec3 normalizeOr(vec3 n, vec3 fallback) { return dot(n, n) > 1e-30 ? normalize(n) : fallback; }

#ifdef SEED_SKINNING
void skinVertex(uvec4 joints, vec4 weights, vec3 local[4], vec3 bindPosition, vec3 bindNormal,
                out vec3 position, out vec3 normal) {
    vec3 y = vec3(0.0), n = vec3(0.0);
    for (int k = 0; k < 4; ++k) {  // zero-weight slots (padding) add exactly zero
        int b = 3 * int(joints[k]);
        y += weights[k] * (u_joints[b].xyz + applyRotation(u_joints[b + 1], local[k]));
        n += weights[k] * applyRotation(u_joints[b + 2], bindNormal);
    }
    position = y;
    normal = normalizeOr(n, bindNormal);
}
#endif

#ifdef PALETTE_SKINNING
void skinVertex(uvec4 joints, vec4 weights, vec3 local[4], vec3 bindPosition, vec3 bindNormal,
                out vec3 position, out vec3 normal) {
    mat4 m = mat4(0.0);
    for (int k = 0; k < 4; ++k) {
        int b = 4 * int(joints[k]);
        m += weights[k] * mat4(u_joints[b], u_joints[b + 1], u_joints[b + 2], u_joints[b + 3]);
    }
    position = (m * vec4(bindPosition, 1.0)).xyz;
    normal = normalizeOr(mat3(m) * bindNormal, bindNormal);
}
#endif

#ifdef DQ_SKINNING
// The translation of the unit dual quaternion (r, d): 2 (r_w d - d_w r + r x d).
vec3 dqTranslation(vec4 r, vec4 d) { return 2.0 * (r.w * d.xyz - d.w * r.xyz + cross(r.xyz, d.xyz)); }

// Scale first (core/skinning/dqs.h): the weight-normalised blend of the joints' bind-space
// stretch A (rows in vec4s 2..4 of each record) moves the bind position, its cofactor the
// normal. For rigid poses every A is the identity and this changes nothing.
void stretchBind(uvec4 joints, vec4 weights, inout vec3 p, inout vec3 n) {
    vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
    for (int k = 0; k < 4; ++k) {
        int b = JOINT_VEC4S * int(joints[k]);
        r0 += weights[k] * u_joints[b + 2];
        r1 += weights[k] * u_joints[b + 3];
        r2 += weights[k] * u_joints[b + 4];
    }
    float sum = weights.x + weights.y + weights.z + weights.w;
    if (!(sum > 0.0)) return;
    r0 /= sum;
    r1 /= sum;
    r2 /= sum;
    mat3 m = transpose(mat3(r0.xyz, r1.xyz, r2.xyz));
    p = m * p + vec3(r0.w, r1.w, r2.w);
    mat3 cof = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    n = normalizeOr(cof * n, n);
}

void skinVertex(uvec4 joints, vec4 weights, vec3 local[4], vec3 bindPosition, vec3 bindNormal,
                out vec3 position, out vec3 normal) {
    stretchBind(joints, weights, bindPosition, bindNormal);
    int pivot = 0;  // the largest weight (first on ties): antipodality is resolved against it
    for (int k = 1; k < 4; ++k)
        if (weights[k] > weights[pivot]) pivot = k;
    vec4 r0 = u_joints[JOINT_VEC4S * int(joints[pivot])];
    vec4 real = vec4(0.0), dual = vec4(0.0);
    for (int k = 0; k < 4; ++k) {
        int b = JOINT_VEC4S * int(joints[k]);
        float w = dot(u_joints[b], r0) < 0.0 ? -weights[k] : weights[k];
        real += w * u_joints[b];
        dual += w * u_joints[b + 1];
    }
    float norm2 = dot(real, real);
    if (norm2 < 1e-8) {  // core::kDqsDegenerateNorm2: linear blend of the joints' transforms
        vec3 y = vec3(0.0), n = vec3(0.0);
        for (int k = 0; k < 4; ++k) {
            int b = JOINT_VEC4S * int(joints[k]);
            y += weights[k] * (applyRotation(u_joints[b], bindPosition) + dqTranslation(u_joints[b], u_joints[b + 1]));
            n += weights[k] * applyRotation(u_joints[b], bindNormal);
        }
        position = y;
        normal = normalizeOr(n, bindNormal);
        return;
    }
    float inv = inversesqrt(norm2);
    real *= inv;
    dual *= inv;
    position = applyRotation(real, bindPosition) + dqTranslation(real, dual);
    normal = applyRotation(real, bindNormal);
}
#endif
