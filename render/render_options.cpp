#include "render/render_options.h"

#include <array>
#include <utility>

namespace render {
namespace {

constexpr std::array<std::pair<DisplayMode, const char*>, 7> kNames{{
    {DisplayMode::Shaded, "shaded"},
    {DisplayMode::Wireframe, "wireframe"},
    {DisplayMode::Weights, "weights"},
    {DisplayMode::Dominant, "dominant"},
    {DisplayMode::Influences, "influences"},
    {DisplayMode::WeightError, "weight-error"},
    {DisplayMode::Scalar, "scalar"},
}};

}  // namespace

const char* toString(DisplayMode mode) {
    for (const auto& [m, name] : kNames)
        if (m == mode) return name;
    return "shaded";
}

std::optional<DisplayMode> displayModeFromString(std::string_view name) {
    for (const auto& [m, n] : kNames)
        if (name == n) return m;
    return std::nullopt;
}

int defaultSamplesFor(std::string_view glRenderer) {
    for (std::string_view software : {"llvmpipe", "softpipe", "SwiftShader"})
        if (glRenderer.find(software) != std::string_view::npos) return 0;
    return 4;
}

}  // namespace render
