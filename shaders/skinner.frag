// Shading of the skinned mesh. Variants (#defines prepended by render::ShaderProgram):
//   (none)             textured, directional + ambient light
//   MODE_WEIGHTS       heatmap of u_joint's weight: viridis fading into a neutral grey at 0
//   MODE_DOMINANT      colour of the largest-weight joint
//   MODE_INFLUENCES    number of non-zero weights (1 blue .. 4 red)
//   MODE_WEIGHT_ERROR  |sum of weights - 1|, grey (exact) to red (>= 1e-2)
//   MODE_SCALAR        a caller's per-vertex value: viridis or ColorBrewer RdBu over
//                      u_scalarRange, clamped values in their own colours
//   WIREFRAME_PASS     the polygon edges drawn over the shaded mesh, flat u_lineColor
// Overlay colours are lit more softly than the texture (u_lit = 0 turns light off, for
// pixel-exact tests) so the ramp stays readable in shadow.

in vec3 tf_position;
in vec3 tf_normal;
in vec2 v_uv;
in float v_weight;
in vec3 v_color;
in float v_error;
in float v_scalar;

uniform sampler2D u_texture;
uniform vec3 u_eye;         // world eye position
uniform vec3 u_lightDir;    // world, unit, from the surface towards the light
uniform int u_lit;          // 0: unlit overlays (tests)
uniform vec4 u_lineColor;   // WIREFRAME_PASS
uniform int u_hasScalars;   // MODE_SCALAR: 0 when the caller gave no (usable) field
uniform vec2 u_scalarRange; // MODE_SCALAR: (min, max) of the legend
uniform int u_scalarRamp;   // MODE_SCALAR: 0 sequential, 1 diverging

out vec4 fragColor;

// matplotlib viridis at t = 0, 0.1, ..., 1; render/color_ramps.cpp holds the same table.
vec3 viridis(float t) {
    const vec3 stops[11] = vec3[11](
        vec3(0.267004, 0.004874, 0.329415), vec3(0.282623, 0.140926, 0.457517),
        vec3(0.253935, 0.265254, 0.529983), vec3(0.206756, 0.371758, 0.553117),
        vec3(0.163625, 0.471133, 0.558148), vec3(0.127568, 0.566949, 0.550556),
        vec3(0.134692, 0.658636, 0.517649), vec3(0.266941, 0.748751, 0.440573),
        vec3(0.477504, 0.821444, 0.318195), vec3(0.741388, 0.873449, 0.149561),
        vec3(0.993248, 0.906157, 0.143936));
    float s = clamp(t, 0.0, 1.0) * 10.0;
    int i = min(int(s), 9);
    return mix(stops[i], stops[i + 1], s - float(i));
}

#if defined(MODE_SCALAR)
// ColorBrewer RdBu, 9 classes, blue (u = -1) to red (u = 1); render/color_ramps.cpp too.
vec3 rdBu(float u) {
    const vec3 stops[9] = vec3[9](
        vec3(33.0, 102.0, 172.0) / 255.0, vec3(67.0, 147.0, 195.0) / 255.0,
        vec3(146.0, 197.0, 222.0) / 255.0, vec3(209.0, 229.0, 240.0) / 255.0,
        vec3(247.0, 247.0, 247.0) / 255.0, vec3(253.0, 219.0, 199.0) / 255.0,
        vec3(244.0, 165.0, 130.0) / 255.0, vec3(214.0, 96.0, 77.0) / 255.0,
        vec3(178.0, 24.0, 43.0) / 255.0);
    float s = (clamp(u, -1.0, 1.0) + 1.0) * 4.0;
    int i = min(int(s), 7);
    return mix(stops[i], stops[i + 1], s - float(i));
}

// render::sequentialScalarColor() / divergingScalarColor(), tolerance included.
vec3 scalarColor(float v) {
    if (u_hasScalars == 0 || isnan(v)) return vec3(0.42, 0.42, 0.44);  // kNoScalarColor
    float lo = u_scalarRange.x, hi = u_scalarRange.y;
    float tol = 1e-4 * max(abs(lo), abs(hi));  // kScalarClampTolerance
    if (u_scalarRamp == 0) {
        if (v > hi + tol) return vec3(1.0, 0.45, 0.85);  // kScalarAboveMaxColor
        if (!(v > lo)) return viridis(0.0);
        return viridis((v - lo) / (hi - lo));
    }
    if (v > hi + tol) return vec3(103.0, 0.0, 31.0) / 255.0;  // kDivergingAboveMaxColor
    if (v < lo - tol) return vec3(5.0, 48.0, 97.0) / 255.0;   // kDivergingBelowMinColor
    if (v > 0.0) return rdBu(v / hi);
    if (v < 0.0) return rdBu(-v / lo);
    return rdBu(0.0);
}
#endif

vec3 baseColor() {
#if defined(MODE_WEIGHTS)
    // render::weightColor(): viridis faded into the zero-weight grey below 0.05
    // (kWeightFadeBand), continuous where the interpolated weight reaches 0.
    return mix(vec3(0.42, 0.42, 0.44), viridis(v_weight), smoothstep(0.0, 0.05, v_weight));
#elif defined(MODE_DOMINANT) || defined(MODE_INFLUENCES)
    return v_color;
#elif defined(MODE_SCALAR)
    return scalarColor(v_scalar);
#elif defined(MODE_WEIGHT_ERROR)
    float t = clamp((log(max(v_error, 1e-12)) / log(10.0) + 6.0) / 4.0, 0.0, 1.0);
    return mix(vec3(0.78, 0.78, 0.76), vec3(0.90, 0.10, 0.08), t);
#else
    return texture(u_texture, v_uv).rgb;
#endif
}

// x^48 by multiplications: pow() is exp2(48 log2 x), two polynomial approximations per
// fragment on software rasterisers (llvmpipe), for the same value.
float pow48(float x) {
    float x3 = x * x * x;
    float x6 = x3 * x3;
    float x12 = x6 * x6;
    float x24 = x12 * x12;
    return x24 * x24;
}

// Blinn-Phong key light + a dim fill from below-behind + ambient. Two-sided: faces seen
// from behind (open meshes, inverted windings) are lit with the flipped normal.
vec3 lighting(vec3 base, float ambient, float diffuse) {
    vec3 n = normalize(tf_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(u_eye - tf_position);
    float key = max(dot(n, u_lightDir), 0.0);
    float fill = max(dot(n, -u_lightDir * vec3(1.0, -1.0, 1.0)), 0.0) * 0.25;
    float spec = pow48(max(dot(n, normalize(u_lightDir + v)), 0.0)) * 0.18;
    return base * (ambient + diffuse * (key + fill)) + vec3(spec) * step(0.0, key);
}

void main() {
#ifdef WIREFRAME_PASS
    fragColor = u_lineColor;
#else
    vec3 base = baseColor();
#if defined(MODE_WEIGHTS) || defined(MODE_DOMINANT) || defined(MODE_INFLUENCES) || defined(MODE_WEIGHT_ERROR) || defined(MODE_SCALAR)
    vec3 color = u_lit != 0 ? lighting(base, 0.55, 0.5) : base;
#else
    vec3 color = lighting(base, 0.22, 0.8);
#endif
    fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);
#endif
}
