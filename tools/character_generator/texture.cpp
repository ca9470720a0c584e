// Texture painting: the body part under each texel is the one the implicit body is deepest
// in along the projection direction (found on coarse maps, then upsampled).
#include "texture.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "skeleton_def.h"

namespace chargen {
namespace {

constexpr double kU0 = -0.9, kV0 = -0.025, kSpan = 1.8;

struct Rgb {
    int r, g, b;
};

// Colour of a body part by its joint's name.
Rgb partColour(const std::string& n) {
    auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
    const bool left = n.size() > 2 && n.compare(n.size() - 2, 2, "_l") == 0;
    if (has("head") || has("jaw") || has("eye")) return {232, 200, 160};
    if (has("neck")) return {205, 175, 145};
    if (has("spine_03")) return {70, 125, 200};
    if (has("spine")) return {95, 160, 215};
    if (has("hips")) return {125, 90, 175};
    if (has("clavicle")) return left ? Rgb{230, 150, 150} : Rgb{150, 190, 230};
    if (has("upperarm")) return left ? Rgb{215, 75, 65} : Rgb{55, 165, 105};
    if (has("forearm")) return left ? Rgb{235, 140, 55} : Rgb{55, 175, 175};
    if (has("hand") || has("thumb") || has("index") || has("middle") || has("ring") || has("pinky"))
        return left ? Rgb{240, 205, 70} : Rgb{140, 200, 85};
    if (has("thigh")) return left ? Rgb{195, 65, 110} : Rgb{65, 105, 200};
    if (has("shin")) return left ? Rgb{230, 115, 135} : Rgb{100, 155, 230};
    if (has("foot") || has("toe")) return left ? Rgb{150, 60, 60} : Rgb{50, 80, 140};
    return {128, 128, 128};
}

}  // namespace

glm::vec2 uvOf(const glm::dvec3& p) {
    return glm::vec2(static_cast<float>((p.x - kU0) / kSpan),
                     static_cast<float>((p.y - kV0) / kSpan));
}

QImage makeTexture(const Body& body) {
    const Rig& r = rig();
    // Depth of the body along the projection on a coarse 256^2 map (13 field samples per
    // texel), then the part on a finer 512^2 map at the depth of the nearest coarse texel.
    constexpr int kCoarse = 256, kMap = 512;
    std::vector<double> depth(kCoarse * kCoarse, 0.0);
    std::vector<bool> inside(kCoarse * kCoarse, false);
    for (int j = 0; j < kCoarse; ++j) {
        for (int i = 0; i < kCoarse; ++i) {
            const double x = kU0 + (i + 0.5) / kCoarse * kSpan;
            const double y = kV0 + (j + 0.5) / kCoarse * kSpan;
            double best = 1e9, bestZ = 0.0;
            for (int k = 0; k <= 12; ++k) {
                const double z = -0.16 + 0.03 * k;
                const double f = body.field({x, y, z});
                if (f < best) best = f, bestZ = z;
            }
            depth[static_cast<size_t>(j * kCoarse + i)] = bestZ;
            inside[static_cast<size_t>(j * kCoarse + i)] = best < 0.03;
        }
    }
    std::vector<Rgb> part(kMap * kMap);
    for (int j = 0; j < kMap; ++j) {
        for (int i = 0; i < kMap; ++i) {
            const size_t c =
                static_cast<size_t>((j * kCoarse / kMap) * kCoarse + i * kCoarse / kMap);
            const double x = kU0 + (i + 0.5) / kMap * kSpan;
            const double y = kV0 + (j + 0.5) / kMap * kSpan;
            part[static_cast<size_t>(j * kMap + i)] =
                inside[c] ? partColour(r.names[static_cast<size_t>(body.jointAt({x, y, depth[c]}))])
                          : Rgb{128, 128, 128};
        }
    }
    QImage image(kTextureSize, kTextureSize, QImage::Format_RGB32);
    image.setDotsPerMeterX(3780);
    image.setDotsPerMeterY(3780);
    constexpr int kSquare = kTextureSize / 32;
    for (int row = 0; row < kTextureSize; ++row) {
        const int py = kTextureSize - 1 - row;  // v = 0 at the bottom
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(row));
        for (int px = 0; px < kTextureSize; ++px) {
            const Rgb c = part[static_cast<size_t>((py * kMap / kTextureSize) * kMap +
                                                   px * kMap / kTextureSize)];
            const int sx = px / kSquare, sy = py / kSquare;
            double f = ((sx + sy) % 2 == 0) ? 1.0 : 0.72;
            const int lx = px % kSquare, ly = py % kSquare;
            if (lx == 0 || ly == 0) f *= 0.8;  // thin line around every square
            if ((sx % 4 == 0 && lx < 3) || (sy % 4 == 0 && ly < 3)) f = 0.18;  // grid every 4
            int rr = static_cast<int>(c.r * f), gg = static_cast<int>(c.g * f),
                bb = static_cast<int>(c.b * f);
            if (px >= kTextureSize / 2 - 1 && px <= kTextureSize / 2) rr = gg = bb = 250;  // x = 0
            line[px] = qRgb(std::clamp(rr, 0, 255), std::clamp(gg, 0, 255), std::clamp(bb, 0, 255));
        }
    }
    return image;
}

}  // namespace chargen
