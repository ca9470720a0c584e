#pragma once
// What to draw and how: display modes, per-frame draw options, offscreen render options
// and the timings a frame reports. Plain values, no GL.

#include <QImage>
#include <QSize>
#include <glm/vec3.hpp>
#include <optional>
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
};

// "shaded", "wireframe", "weights", "dominant", "influences", "weight-error".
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
    int weightJoint = 0;       // Weights mode: joint index
    bool skeleton = false;     // bones and joints over the mesh
    int selectedJoint = -1;    // highlighted in the skeleton overlay, -1 for none
    bool lit = true;           // false: overlay modes unlit (exact ramp colours, for tests)
    glm::vec3 background{0.16f, 0.17f, 0.19f};
    float jointSizePx = 0.0f;  // 0: from the viewport height
};

// Milliseconds spent in the last frame (or averaged over RenderOptions::repeat frames).
struct FrameStats {
    double skinMs = 0.0;    // CPU backends: skin(); GPU: joint block build + upload
    double uploadMs = 0.0;  // CPU backends: streaming the deformed vertices
    double drawMs = 0.0;    // CPU time issuing the draw calls
    double gpuMs = -1.0;    // GL_TIME_ELAPSED of the frame's draws; -1 when unavailable
    double frameMs = 0.0;   // offscreen only: whole frame until glFinish() returns
    int frames = 0;         // frames averaged
};

struct RenderOptions {
    QSize size{960, 720};
    std::string backend = "gpu-lbs-seed";  // any name registerCpuBackends/registerGpuBackends add
    DrawOptions draw;
    // Without a camera the deformed mesh is framed from yawDeg/pitchDeg.
    std::optional<OrbitCamera> camera;
    float yawDeg = 30.0f;
    float pitchDeg = 15.0f;
    QImage texture;         // null: a generated checker
    int samples = 4;        // MSAA samples of the offscreen framebuffer (0: none)
    int repeat = 1;         // frames rendered (timings averaged; the image is the last one)
    FrameStats* stats = nullptr;  // filled when non-null
};

}  // namespace render
