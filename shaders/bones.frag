// Skeleton overlay bones: flat faces lit from the eye and the key light, so each face of an
// octahedron reads at its own brightness, with a dark outline along every face edge (the
// distance to the nearest edge in pixels from the barycentrics' screen derivatives: the
// single-pass wireframe of Baerentzen et al., "Single-pass Wireframe Rendering", SIGGRAPH
// 2006 sketch). u_alpha scales opacity: the overlay draws twice, faint with the depth test
// off (bones inside the mesh stay visible), then opaque where not hidden.

in vec3 v_world;
in vec4 v_color;
in vec3 v_bary;

uniform vec3 u_eye;
uniform vec3 u_lightDir;  // unit, towards the light
uniform float u_alpha;
uniform float u_fillAlpha;  // the faces' share of u_alpha (the outline has all of it)
uniform float u_outlinePx;  // outline width in pixels

out vec4 fragColor;

void main() {
    vec3 n = normalize(cross(dFdx(v_world), dFdy(v_world)));
    vec3 toEye = normalize(u_eye - v_world);
    if (dot(n, toEye) < 0.0) n = -n;
    float light = 0.35 + 0.4 * dot(n, toEye) + 0.35 * max(dot(n, u_lightDir), 0.0);
    vec3 shaded = v_color.rgb * min(light, 1.15);
    vec3 px = v_bary / max(fwidth(v_bary), vec3(1e-6));
    float edge = min(min(px.x, px.y), px.z);
    float outline = 1.0 - smoothstep(u_outlinePx - 0.5, u_outlinePx + 0.5, edge);
    float alpha = v_color.a * u_alpha * mix(u_fillAlpha, 1.0, outline);
    fragColor = vec4(mix(shaded, v_color.rgb * 0.22, outline), alpha);
}
