#pragma once
// What to draw and how: display modes, per-frame draw options, offscreen render options
// and the timings a frame reports. Plain values, no GL.

#include <QImage>
#include <QSize>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "render/camera.h"

namespace render {

enum class DisplayMode {
    Shaded,       // textured, lit
    Wireframe,    // shaded with the polygon edges over it
    Weights,      // heatmap of one joint's weights (DrawOptions::weightJoint)
    Dominant,     // colour of each vertex's largest-weight joint
    Influences,   // number of non-zero weights
    WeightError,  // |sum of weights - 1|
    Scalar,       // heatmap of a per-vertex value the caller computes (DrawOptions::scalars)
};

// How DisplayMode::Scalar maps a value to a colour (render/color_ramps.h has both ramps).
enum class ScalarRamp {
    Sequential,  // viridis over [scalarMin, scalarMax] (distances: |A - B| in metres)
    Diverging,   // blue (scalarMin) - white (0) - red (scalarMax) (signed: log2 volume ratio)
};

// "shaded", "wireframe", "weights", "dominant", "influences", "weight-error", "scalar".
const char* toString(DisplayMode mode);
// The inverse of toString(); nullopt for an unknown name.
std::optional<DisplayMode> displayModeFromString(std::string_view name);

// The antialiasing (MSAA samples) a viewport uses when the user has not chosen, from the
// driver's GL_RENDERER string: none on software rasterisers (llvmpipe, softpipe,
// SwiftShader: every sample is CPU time there, and they are what remote and virtual
// desktops run), else 4.
int defaultSamplesFor(std::string_view glRenderer);

struct DrawOptions {
    DisplayMode mode = DisplayMode::Shaded;
    int weightJoint = 0;     // Weights mode: joint index
    bool skeleton = false;   // bones and joints over the mesh
    int selectedJoint = -1;  // highlighted in the skeleton overlay, -1 for none
    bool lit = true;         // false: overlay modes unlit (exact ramp colours, for tests)
    glm::vec3 background{0.16f, 0.17f, 0.19f};
    float jointSizePx = 0.0f;  // 0: from the viewport height

    // Orientation aids, all off by default (an offscreen render draws what it asks for):
    bool grid = false;       // ground grid on y = 0 under the character (render/grid_overlay.h)
    bool axisGizmo = false;  // world axes in the bottom-left corner (render/axis_gizmo.h)
    bool jointAxes = false;  // each joint's local X/Y/Z (render/joint_axes_overlay.h)

    // DisplayMode::Scalar. The renderer reads these spans during draw() only and keeps no
    // reference; they need not outlive the call.
    // One value per mesh vertex (vertexCount floats), interpolated across each triangle and
    // then mapped to a colour per pixel, as the weights heatmap does. Empty, or a size other
    // than the vertex count (a field computed for another character): every vertex in the
    // neutral kNoScalarColor. A NaN value greys its triangles (where the driver keeps NaN
    // through interpolation, as Mesa and the desktop drivers do).
    std::span<const float> scalars;
    // The legend's range. Sequential: viridis from min to max, above max the clamp colour,
    // at or below min the ramp start. Diverging: expects min <= 0 <= max; white at 0, each
    // half scaled to its own end (an asymmetric range keeps white at 0), beyond either end
    // the darker clamp colours. "Beyond" means by more than kScalarClampTolerance of the
    // range's magnitude, so a legend fitted to the field's own extremes shows no clamping
    // (render/color_ramps.h: sequentialScalarColor(), divergingScalarColor()).
    float scalarMin = 0.0f;
    float scalarMax = 1.0f;
    ScalarRamp scalarRamp = ScalarRamp::Sequential;
    // Identifies the contents of `scalars`: the values are uploaded only when this,
    // scalars.data() or the size differs from the last upload (so a field that did not
    // change this frame costs no transfer); 0 uploads every frame. Bump it whenever the
    // values change in place. Two fields in different arrays may keep counters of their
    // own: the address tells them apart.
    std::uint64_t scalarVersion = 0;

    // Ghost wireframe, drawn in any display mode: the mesh's polygon edges (those the
    // Wireframe mode draws) at these positions, e.g. a second skinning method's result,
    // over the shaded mesh: blended, depth-tested against it, the mesh pushed back a little
    // so edges where both surfaces coincide still show. Empty, or a size other than the
    // vertex count: no ghost. World space, like the deformed mesh.
    std::span<const glm::vec3> ghostPositions;
    // Edge colour; alpha blends it over what is behind (default: translucent light cyan).
    glm::vec4 ghostColor{0.55f, 0.95f, 1.0f, 0.6f};
    // As scalarVersion, for ghostPositions (0: upload every frame).
    std::uint64_t ghostVersion = 0;
};

// Milliseconds spent in the last frame, or averaged over `frames` frames (offscreen:
// RenderOptions::repeat; the viewport: its last half second). The one frame-statistics type:
// the renderer fills it per frame, the viewport averages it, the Backend dock shows it.
struct FrameStats {
    double skinMs = 0.0;    // CPU backends: skin(); GPU: joint block build + upload
    double uploadMs = 0.0;  // CPU backends: streaming the deformed vertices
    double drawMs = 0.0;    // CPU time issuing the draw calls
    double gpuMs = -1.0;    // GL_TIME_ELAPSED of the frame's draws; -1 when unavailable
    double frameMs = 0.0;   // whole frame (offscreen: until glFinish() returns; viewport: paintGL)
    double fps = 0.0;       // viewport: frames drawn per second while playing; 0 otherwise
    int frames = 0;         // frames averaged
    bool gpuTimed() const { return gpuMs >= 0.0; }
    friend bool operator==(const FrameStats&, const FrameStats&) = default;
};

struct RenderOptions {
    QSize size{960, 720};
    std::string backend = "gpu-lbs-seed";  // any name registerCpuBackends/registerGpuBackends add
    // Passed to Renderer::draw() as it is: draw.scalars / draw.ghostPositions must stay
    // valid until renderToImage() returns.
    DrawOptions draw;
    // Without a camera the deformed mesh is framed from yawDeg/pitchDeg.
    std::optional<OrbitCamera> camera;
    float yawDeg = 30.0f;
    float pitchDeg = 15.0f;
    QImage texture;               // null: a generated checker
    bool jointNames = false;      // every joint's name over the image (render/joint_labels.h)
    int samples = 4;              // MSAA samples of the offscreen framebuffer (0: none)
    int repeat = 1;               // frames rendered (timings averaged; the image is the last one)
    FrameStats* stats = nullptr;  // filled when non-null
};

}  // namespace render
