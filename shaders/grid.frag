// Ground grid colours: white lines of low opacity over the background (major ones brighter),
// the world X and Z axes tinted red and blue, all fading out towards the edge of the disc
// under the character; minor lines fade where they crowd closer than a few pixels.

in vec3 v_world;
flat in int v_kind;

uniform vec3 u_eye;
uniform vec2 u_fadeCentre;    // world xz
uniform float u_fadeRadius;   // metres: nothing beyond
uniform float u_minor;        // metres between minor lines
uniform float u_pixelsPerUnit;  // viewport height / (2 tan(fovY / 2))

out vec4 fragColor;

void main() {
    float r = length(v_world.xz - u_fadeCentre);
    float fade = 1.0 - smoothstep(0.35 * u_fadeRadius, u_fadeRadius, r);
    vec4 color;
    if (v_kind == 2) {
        color = vec4(0.86, 0.34, 0.36, 0.55);
    } else if (v_kind == 3) {
        color = vec4(0.36, 0.52, 0.92, 0.55);
    } else if (v_kind == 1) {
        color = vec4(1.0, 1.0, 1.0, 0.16);
    } else {
        float spacingPx = u_minor * u_pixelsPerUnit / max(length(v_world - u_eye), 1e-6);
        color = vec4(1.0, 1.0, 1.0, 0.065 * smoothstep(4.0, 10.0, spacingPx));
    }
    fragColor = vec4(color.rgb, color.a * fade);
}
