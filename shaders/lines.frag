// Skeleton overlay colours. u_alpha scales opacity: the renderer draws the overlay twice,
// faint with depth test off (so bones inside the mesh stay visible) then opaque where not
// hidden.

#ifdef POINTS
in vec4 g_color;
#else
in vec4 f_color;
in float f_across;
#endif

uniform float u_alpha;

out vec4 fragColor;

void main() {
#ifdef POINTS
    // Round joint with a dark rim.
    vec2 p = gl_PointCoord * 2.0 - 1.0;
    float r = dot(p, p);
    if (r > 1.0) discard;
    vec3 color = r > 0.55 ? g_color.rgb * 0.35 : g_color.rgb;
    fragColor = vec4(color, g_color.a * u_alpha);
#else
    float edge = 1.0 - smoothstep(0.6, 1.0, abs(f_across));
    fragColor = vec4(f_color.rgb, f_color.a * u_alpha * edge);
#endif
}
