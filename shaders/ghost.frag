// Ghost wireframe: one colour; its alpha blends the edges over the shaded mesh.

uniform vec4 u_color;

out vec4 fragColor;

void main() { fragColor = u_color; }
