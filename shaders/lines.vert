// Skeleton overlay: bones (GL_LINES, widened by lines.geom) and joints (GL_POINTS, round
// sprites when POINTS is defined). Positions are world space, colours per vertex.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_size;  // POINTS: diameter in pixels

uniform mat4 u_viewProj;

out vec4 g_color;

void main() {
    g_color = a_color;
    gl_Position = u_viewProj * vec4(a_position, 1.0);
#ifdef POINTS
    gl_PointSize = a_size;
#endif
}
