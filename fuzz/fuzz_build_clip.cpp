// libFuzzer target for core::buildClip(): the fuzz bytes are decoded into a small RawClip
// (nodes, parents, rest transforms, channels with their times, values and interpolation,
// joint nodes, duration, key rate), with NaN, infinities, huge and mismatched values among
// the choices. buildClip() must refuse with an error, or return a clip whose timing is
// sane and whose samples are finite whenever every number given was finite and moderate.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/animation.h"
#include "fuzz/clip_checks.h"

namespace {

// Values above this are "huge": a chain of 8 nodes scaled by it still fits in float, so
// the finiteness of samples is only demanded when every value stayed below.
constexpr double kModerate = 1e4;

// Reads the fuzz bytes front to back; past the end every read gives 0, so any length
// decodes to some clip.
class Decoder {
public:
    Decoder(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}

    std::uint8_t byte() { return m_pos < m_size ? m_data[m_pos++] : 0; }

    // One number: a special value, a small fraction, or raw float bits (any float at all).
    double number() {
        const std::uint8_t kind = byte();
        switch (kind % 8) {
            case 0:
                return note(std::numeric_limits<double>::quiet_NaN());
            case 1:
                return note(kind & 8 ? std::numeric_limits<double>::infinity()
                                     : -std::numeric_limits<double>::infinity());
            case 2:
                return 0.0;
            case 3:
                return kind & 8 ? 1.0 : -1.0;
            case 4: {
                float f = 0.0f;
                const std::uint32_t bits = std::uint32_t(byte()) | std::uint32_t(byte()) << 8 |
                                           std::uint32_t(byte()) << 16 |
                                           std::uint32_t(byte()) << 24;
                std::memcpy(&f, &bits, sizeof f);
                return note(double(f));
            }
            default:
                return (double(byte()) - 128.0) / 32.0;  // moderate, both signs
        }
    }

    // Nothing non-finite or huge came out of number() so far.
    bool moderate() const { return m_moderate; }

private:
    double note(double v) {
        if (!(std::abs(v) <= kModerate)) m_moderate = false;
        return v;
    }
    const std::uint8_t* m_data;
    std::size_t m_size, m_pos = 0;
    bool m_moderate = true;
};

glm::dvec3 vec3(Decoder& in) {
    const double x = in.number(), y = in.number();
    return {x, y, in.number()};
}

glm::dquat quat(Decoder& in) {
    const double x = in.number(), y = in.number(), z = in.number();
    return {in.number(), x, y, z};  // glm takes (w, x, y, z)
}

// Times mostly increasing from a start (so the valid path is reached), sometimes raw.
std::vector<double> times(Decoder& in, int count) {
    std::vector<double> t;
    const bool raw = in.byte() % 4 == 0;
    double at = raw ? 0.0 : double(in.byte() % 4) / 8.0;
    for (int k = 0; k < count; ++k) {
        t.push_back(raw ? in.number() : at);
        at += double(in.byte() % 16 + 1) / 16.0;
    }
    return t;
}

template <class V>
void channel(Decoder& in, core::Channel<V>& c, V (*value)(Decoder&)) {
    const std::uint8_t shape = in.byte();
    const int keys = shape % 5;  // 0: not animated
    if (keys == 0) return;
    c.interpolation = core::ChannelInterpolation((shape >> 3) % 3);
    c.times = times(in, keys);
    int values = c.interpolation == core::ChannelInterpolation::CubicSpline ? 3 * keys : keys;
    if (shape & 0x80) values += (shape & 0x40) ? 1 : -1;  // a count that does not match
    for (int v = 0; v < values; ++v) c.values.push_back(value(in));
}

core::RawClip decode(Decoder& in) {
    core::RawClip raw;
    raw.name = "fuzz";
    const int nodes = in.byte() % 9;  // 0: refused, 1..8 nodes
    for (int i = 0; i < nodes; ++i) {
        core::ClipNode n;
        n.parent = int(in.byte() % std::uint8_t(nodes + 2)) - 2;  // -2 .. nodes-1: some invalid
        if (in.byte() & 1) {
            n.rest.translation = vec3(in);
            n.rest.rotation = quat(in);
            n.rest.scale = vec3(in);
        }
        channel(in, n.translation, vec3);
        channel(in, n.rotation, quat);
        channel(in, n.scale, vec3);
        raw.nodes.push_back(std::move(n));
    }
    const int joints = in.byte() % 5;
    for (int j = 0; j < joints; ++j) raw.jointNodes.push_back(int(in.byte() % (nodes + 1)));
    // The duration: the last key plus a little, or any number.
    double last = 0.0;
    for (const core::ClipNode& n : raw.nodes)
        for (const auto* t : {&n.translation.times, &n.rotation.times, &n.scale.times})
            if (!t->empty() && std::isfinite(t->back())) last = std::max(last, t->back());
    raw.duration = in.byte() % 2 ? last + double(in.byte()) / 64.0 : in.number();
    raw.keyRate = in.byte() % 2 ? 0.0f : float(in.number());
    return raw;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Decoder in(data, size);
    core::RawClip raw = decode(in);
    core::Report report;
    const auto clip = core::buildClip(std::move(raw), report, "fuzz");
    FUZZ_CHECK(clip.has_value() != report.hasErrors(), "result and report disagree");
    if (!clip) return 0;
    fuzz::checkClipTiming(*clip);
    fuzz::sampleEverywhere(*clip, in.moderate());
    // The import worker rebuilds clips from toRawClip(): that must always be accepted.
    core::Report again;
    const auto rebuilt = core::buildClip(clip->toRawClip(), again, "again");
    FUZZ_CHECK(rebuilt.has_value(), "a built clip's toRawClip() is refused");
    FUZZ_CHECK(rebuilt->frameCount() == clip->frameCount(), "rebuilt clip has other keys");
    return 0;
}
