// Ground grid (render::GridOverlay): lines on y = 0 from a static buffer laid out around the
// grid origin, moved under the character by u_origin (a whole number of major cells, so the
// lines stay on the same world positions).

layout(location = 0) in vec2 a_local;  // xz relative to the grid origin
layout(location = 1) in float a_along;  // 0: the line runs along x; 1: along z
layout(location = 2) in float a_major;  // 1 on major lines

uniform mat4 u_viewProj;
uniform vec2 u_origin;  // world xz of the grid origin
uniform float u_minor;  // metres between minor lines

out vec3 v_world;
flat out int v_kind;  // 0 minor, 1 major, 2 the X axis (z = 0), 3 the Z axis (x = 0)

void main() {
    vec2 w = a_local + u_origin;
    // The coordinate that stays constant along the line tells the world axes apart.
    float across = a_along < 0.5 ? w.y : w.x;
    if (abs(across) < 0.01 * u_minor)
        v_kind = a_along < 0.5 ? 2 : 3;
    else
        v_kind = a_major > 0.5 ? 1 : 0;
    v_world = vec3(w.x, 0.0, w.y);
    gl_Position = u_viewProj * vec4(v_world, 1.0);
}
