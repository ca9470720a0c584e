// Clip sampling: key interpolation, forward kinematics, rigid decomposition.
//
// Slerp: K. Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985, on the
// shortest arc with the nlerp fallback near parallel keys (glm::slerp does both).
#include "import/internal/clip_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <unordered_set>

#include <glm/gtc/matrix_transform.hpp>

namespace import::internal {
namespace {

template <class V>
struct Track {
    std::vector<double> times;  // ticks, strictly increasing after cleaning
    std::vector<V> values;
};

struct NodeTrack {
    int node = -1;
    Track<glm::dvec3> position;
    Track<glm::dquat> rotation;
    Track<glm::dvec3> scaling;
};

glm::dvec3 toGlm(const aiVector3D& v) {
    return {v.x, v.y, v.z};
}
glm::dquat toGlm(const aiQuaternion& q) {
    const glm::dquat g(q.w, q.x, q.y, q.z);  // aiQuaternion and glm both take (w, x, y, z)
    const double len = glm::length(g);
    return std::isfinite(len) && len > 1e-12 ? g / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x + v.y + v.z);
}
bool finite(const glm::dquat& q) {
    return std::isfinite(q.x + q.y + q.z + q.w);
}

// Copies keys, dropping non-finite ones; sorts them when times do not increase
// (bad-inputs 42), keeping the last of equal times. Returns true when it reordered.
template <class Key, class V>
bool cleanKeys(const Key* keys, unsigned count, Track<V>& out) {
    std::vector<std::pair<double, V>> k;
    for (unsigned i = 0; keys && i < count; ++i) {
        const V v = toGlm(keys[i].mValue);
        if (std::isfinite(keys[i].mTime) && finite(v)) k.emplace_back(keys[i].mTime, v);
    }
    bool sorted = true;
    for (size_t i = 1; i < k.size(); ++i) sorted = sorted && k[i].first > k[i - 1].first;
    if (!sorted)
        std::stable_sort(k.begin(), k.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
    for (size_t i = 0; i < k.size(); ++i) {
        if (!out.times.empty() && out.times.back() == k[i].first) {
            out.values.back() = k[i].second;
            continue;
        }
        out.times.push_back(k[i].first);
        out.values.push_back(k[i].second);
    }
    return !sorted;
}

glm::dvec3 mix(const glm::dvec3& a, const glm::dvec3& b, double t) {
    return a + (b - a) * t;
}
glm::dquat mix(const glm::dquat& a, const glm::dquat& b, double t) {
    return glm::normalize(glm::slerp(a, b, t));
}

template <class V>
V evaluate(const Track<V>& track, double time) {
    const auto& t = track.times;
    if (time <= t.front()) return track.values.front();
    if (time >= t.back()) return track.values.back();
    const size_t i =
        static_cast<size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()) - 1;
    return mix(track.values[i], track.values[i + 1], (time - t[i]) / (t[i + 1] - t[i]));
}

// The node's rest transform split into T, R, S: the value of a component without keys.
void restComponents(const aiNode& node, NodeTrack& track) {
    aiVector3D s, p;
    aiQuaternion r;
    node.mTransformation.Decompose(s, r, p);
    if (track.position.times.empty()) track.position = {{0.0}, {toGlm(p)}};
    if (track.rotation.times.empty()) track.rotation = {{0.0}, {toGlm(r)}};
    if (track.scaling.times.empty()) track.scaling = {{0.0}, {toGlm(s)}};
}

std::vector<NodeTrack> tracksOf(const aiAnimation& anim, const NodeTable& nodes, ClipReport& clip,
                                core::Report& report, const std::string& file) {
    std::vector<NodeTrack> tracks;
    std::unordered_set<int> seen;
    std::string firstMissing;
    for (unsigned c = 0; anim.mChannels && c < anim.mNumChannels; ++c) {
        const aiNodeAnim* ch = anim.mChannels[c];
        const int node = ch ? nodes.find(ch->mNodeName.C_Str()) : -1;
        const bool hasKeys =
            ch && (ch->mNumPositionKeys + ch->mNumRotationKeys + ch->mNumScalingKeys) > 0;
        if (node < 0 || !hasKeys || !seen.insert(node).second) {  // bad-inputs 38, 41
            if (ch && node < 0 && firstMissing.empty()) firstMissing = ch->mNodeName.C_Str();
            ++clip.channelsSkipped;
            continue;
        }
        NodeTrack t;
        t.node = node;
        bool reordered = cleanKeys(ch->mPositionKeys, ch->mNumPositionKeys, t.position);
        reordered |= cleanKeys(ch->mRotationKeys, ch->mNumRotationKeys, t.rotation);
        reordered |= cleanKeys(ch->mScalingKeys, ch->mNumScalingKeys, t.scaling);
        clip.keysReordered += reordered ? 1 : 0;
        restComponents(*nodes.nodes[size_t(node)], t);
        tracks.push_back(std::move(t));
    }
    if (clip.channelsSkipped > 0)
        report.warning(
            file, 0,
            "clip '" + clip.name + "': " + std::to_string(clip.channelsSkipped) +
                " channels skipped (absent node, no keys or repeated)" +
                (firstMissing.empty() ? "" : "; first absent node: '" + firstMissing + "'"));
    if (clip.keysReordered > 0)
        report.warning(file, 0,
                       "clip '" + clip.name + "': key times of " +
                           std::to_string(clip.keysReordered) +
                           " channels were not increasing and were sorted");
    clip.channels = static_cast<int>(tracks.size());
    return tracks;
}

// Key rate of the clip when every key time lies on one grid, else 0.
double gridRate(const std::vector<NodeTrack>& tracks, double start, double tps) {
    std::vector<double> times;
    for (const NodeTrack& t : tracks)
        for (const auto* ts : {&t.position.times, &t.rotation.times, &t.scaling.times})
            if (ts->size() > 1 || (ts->size() == 1 && (*ts)[0] != 0.0))
                times.insert(times.end(), ts->begin(), ts->end());
    std::sort(times.begin(), times.end());
    double step = 0.0;
    for (size_t i = 1; i < times.size(); ++i) {
        const double d = (times[i] - times[i - 1]) / tps;
        if (d > 1e-9 && (step == 0.0 || d < step)) step = d;
    }
    if (step == 0.0) return 0.0;
    auto onGrid = [&](double r, double tolerance) {
        for (double t : times) {
            const double f = (t - start) / tps * r;
            if (std::abs(f - std::round(f)) > tolerance) return false;
        }
        return true;
    };
    // Files round their rates (BVH frame time 0.0083333 s, Collada keys at 41.6666 ms):
    // prefer the whole rate when every key is within 1% of a frame of it.
    double rate = 1.0 / step;
    if (const double whole = std::round(rate); whole >= 1.0 && onGrid(whole, 1e-2))
        rate = whole;
    else if (!onGrid(rate, 1e-3))
        return 0.0;
    if (rate > 240.0) return 0.0;
    if (rate < 24.0)
        rate *= std::ceil(24.0 / rate - 1e-9);  // sparse keys: a multiple keeps them on the grid
    return rate;
}

// Relative distance of a world 3x3 part from the rigid motion of the bind 3x3 part.
double deviation(const glm::dmat4& world, const glm::dmat3& bindInRigidFrame, double bindSize) {
    const glm::dmat3 predicted = glm::mat3_cast(rigidPart(world).rotation) * bindInRigidFrame;
    const glm::dmat3 actual(world);
    double worst = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            worst = std::max(worst, std::abs(actual[c][r] - predicted[c][r]));
    return worst / bindSize;
}

}  // namespace

std::optional<core::Animation> sampleClip(const aiAnimation& anim, const NodeTable& nodes,
                                          const JointSet& joints, const ImportOptions& options,
                                          const std::function<bool()>& cancelled, ClipReport& clip,
                                          core::Report& report, const std::string& file) {
    std::vector<NodeTrack> tracks = tracksOf(anim, nodes, clip, report, file);
    if (tracks.empty()) {
        report.warning(file, 0, "clip '" + clip.name + "' has no usable channel; skipped");
        return std::nullopt;
    }
    // Timing (bad-inputs 39): 0 or non-finite ticks per second means unknown.
    const bool tpsKnown = std::isfinite(anim.mTicksPerSecond) && anim.mTicksPerSecond > 0.0;
    const double tps = tpsKnown ? anim.mTicksPerSecond : options.defaultTicksPerSecond;
    clip.ticksPerSecond = tps;
    clip.ticksPerSecondGuessed = !tpsKnown;
    clip.fileDurationTicks = anim.mDuration;
    double start = INFINITY, end = -INFINITY;
    for (const NodeTrack& t : tracks)
        for (const auto* ts : {&t.position.times, &t.rotation.times, &t.scaling.times})
            if (ts->size() > 1 || (ts->size() == 1 && (*ts)[0] != 0.0)) {  // not a constant
                start = std::min(start, ts->front());
                end = std::max(end, ts->back());
            }
    if (!(start <= end)) start = end = 0.0;  // only single keys at 0: a static pose
    clip.startTicks = start;
    clip.endTicks = end;
    clip.durationSeconds = (end - start) / tps;
    // File data reach integers only through range checks (bad-inputs: a mutated key time of
    // 1e30 ticks once overflowed the frame count below).
    if (!std::isfinite(clip.durationSeconds) || clip.durationSeconds > kMaxClipSeconds) {
        char numbers[96];
        std::snprintf(numbers, sizeof numbers, "%.3g s (key times up to %.3g ticks at %.3g ticks/s)",
                      clip.durationSeconds, end, tps);
        report.warning(file, 0, "clip '" + clip.name + "' lasts " + numbers + ", more than " +
                                    std::to_string(static_cast<long long>(kMaxClipSeconds)) + " s; skipped");
        return std::nullopt;
    }
    // Sample rate and frame count, bounded by maxClipSamples.
    const double detected = gridRate(tracks, start, tps);
    double rate = options.sampleRate > 0.0f ? options.sampleRate
                                            : (detected > 0.0 ? detected : kDefaultSampleRate);
    clip.sampleRateFromKeys = options.sampleRate <= 0.0f && detected > 0.0;
    const double n = clip.durationSeconds * rate;
    const long long jointCount = std::max<long long>(1, static_cast<long long>(joints.node.size()));
    const long long maxFrames = std::max<long long>(2, options.maxClipSamples / jointCount);
    // Over the bound (or not a number) goes to the bound without converting it.
    long long frames = maxFrames + 1;
    if (n >= 0.0 && n < double(maxFrames))
        frames = (std::abs(n - std::round(n)) < 1e-3 ? std::llround(n) : static_cast<long long>(std::ceil(n))) + 1;
    if (frames > maxFrames) {
        rate = double(maxFrames - 1) / clip.durationSeconds;
        frames = maxFrames;
        clip.sampleRateFromKeys = false;
        report.warning(
            file, 0,
            "clip '" + clip.name + "' is long; sampled at " + std::to_string(rate) + " frames/s");
    }
    clip.sampleRate = static_cast<float>(rate);
    clip.frameCount = static_cast<int>(frames);

    // Per joint: the bind 3x3 part expressed in the bind's rigid frame, for the deviation.
    std::vector<glm::dmat3> bindRel(joints.bind.size());
    std::vector<double> bindSize(joints.bind.size(), 0.0);
    for (size_t j = 0; j < joints.bind.size(); ++j) {
        bindRel[j] = glm::transpose(glm::mat3_cast(rigidPart(joints.bind[j]).rotation)) *
                     glm::dmat3(joints.bind[j]);
        for (int c = 0; c < 3; ++c) bindSize[j] = std::max(bindSize[j], glm::length(bindRel[j][c]));
        if (!(bindSize[j] > 0.0) || !std::isfinite(bindSize[j])) bindSize[j] = 1.0;
    }
    core::RawAnimation raw;
    raw.name = clip.name;
    raw.keyRate = clip.sampleRate;
    raw.keys.reserve(static_cast<size_t>(frames));
    std::vector<glm::dmat4> local(nodes.restLocal), world(nodes.restLocal.size());
    for (long long f = 0; f < frames; ++f) {
        if (f % 64 == 0 && cancelled()) return std::nullopt;
        const double ticks = start + double(f) / rate * tps;
        for (const NodeTrack& t : tracks)
            local[size_t(t.node)] = glm::translate(glm::dmat4(1.0), evaluate(t.position, ticks)) *
                                    glm::mat4_cast(evaluate(t.rotation, ticks)) *
                                    glm::scale(glm::dmat4(1.0), evaluate(t.scaling, ticks));
        worldTransforms(nodes, local, world);
        core::Pose pose = joints.bindPose;
        for (size_t j = 0; j < joints.node.size(); ++j) {
            if (joints.node[j] < 0) continue;  // a bone without node stays in its bind pose
            const glm::dmat4& w = world[size_t(joints.node[j])];
            const RigidPart r = rigidPart(w);
            if (!r.finite) continue;
            pose.positions[j] = glm::vec3(r.translation);
            pose.orientations[j] = glm::quat(r.rotation);
            clip.maxScaleShearDeviation =
                std::max(clip.maxScaleShearDeviation, deviation(w, bindRel[j], bindSize[j]));
        }
        raw.keys.push_back(std::move(pose));
    }
    return core::buildAnimation(std::move(raw), report, file);
}

}  // namespace import::internal
