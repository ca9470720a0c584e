// Ghost wireframe (render/ghost_wireframe.h): the mesh's polygon edges at the positions of a
// second deformation, world space, drawn as GL_LINES.

layout(location = 0) in vec3 a_position;

uniform mat4 u_viewProj;

void main() { gl_Position = u_viewProj * vec4(a_position, 1.0); }
