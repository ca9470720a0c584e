// Widens each line into a screen-space quad u_width pixels wide: core profiles cap
// glLineWidth at 1, which is too thin to read bones on a high-resolution render.

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport;  // pixels
uniform float u_width;    // pixels

in vec4 g_color[];
out vec4 f_color;
out float f_across;  // -1..1 across the line, for a soft edge

void main() {
    vec4 a = gl_in[0].gl_Position;
    vec4 b = gl_in[1].gl_Position;
    // A bone crossing the eye plane would flip; the overlay is only drawn framed, skip it.
    if (a.w <= 0.0 || b.w <= 0.0) return;
    vec2 sa = a.xy / a.w * u_viewport;
    vec2 sb = b.xy / b.w * u_viewport;
    vec2 dir = sb - sa;
    dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
    vec2 offset = vec2(-dir.y, dir.x) * u_width / u_viewport;  // NDC half-width x 2 / 2
    gl_Position = vec4(a.xy + offset * a.w, a.zw); f_color = g_color[0]; f_across = 1.0; EmitVertex();
    gl_Position = vec4(a.xy - offset * a.w, a.zw); f_color = g_color[0]; f_across = -1.0; EmitVertex();
    gl_Position = vec4(b.xy + offset * b.w, b.zw); f_color = g_color[1]; f_across = 1.0; EmitVertex();
    gl_Position = vec4(b.xy - offset * b.w, b.zw); f_color = g_color[1]; f_across = -1.0; EmitVertex();
    EndPrimitive();
}
