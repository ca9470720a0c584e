// Skeleton overlay bones (render::SkeletonOverlay): tapered octahedra as non-indexed
// triangles, world positions, a colour per vertex. Each triangle's corner (gl_VertexID % 3:
// the draw starts at vertex 0) becomes a barycentric coordinate for the outline.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;

uniform mat4 u_viewProj;

out vec3 v_world;
out vec4 v_color;
out vec3 v_bary;

void main() {
    int corner = gl_VertexID % 3;
    v_bary = vec3(corner == 0 ? 1.0 : 0.0, corner == 1 ? 1.0 : 0.0, corner == 2 ? 1.0 : 0.0);
    v_world = a_position;
    v_color = a_color;
    gl_Position = u_viewProj * vec4(a_position, 1.0);
}
