// Clip building: Assimp's node channels as core channels on the pruned node hierarchy.
//
// Nothing is resampled: core evaluates each channel on its own keys (linear / slerp, or
// what the file says for glTF) and walks the hierarchy (core/sampling.h), so a time between
// keys gives what Assimp's own convention (lerp positions and scales, slerp rotations, per
// node, then the node hierarchy) gives there.
#include "import/internal/clip_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include <glm/gtc/quaternion.hpp>

#include "import/internal/clip_analysis.h"

namespace import::internal {
namespace {

using VecChannel = core::Channel<glm::dvec3>;
using RotChannel = core::Channel<glm::dquat>;

// Keys dropped while cleaning: not finite (time or value). The first
// one is named in the clip's warning (glTF-Validator reports such keys one by one).
struct DroppedKeys {
    int count = 0;
    std::string first;    // "node 'x', rotation key 3"
    double length = 0.0;  // non-unit rotations: the first one's length
};

struct NodeChannels {
    int node = -1;  // NodeTable index
    VecChannel translation;
    RotChannel rotation;
    VecChannel scale;
    // Keys cleaning dropped, per component (translation, rotation, scale), and rotation
    // keys it normalised: reported unless the file's own channel replaces the component
    // (applyFileChannels()).
    DroppedKeys dropped[3];
    DroppedKeys nonUnit;
};

glm::dvec3 toGlm(const aiVector3D& v) {
    return {v.x, v.y, v.z};
}
// As stored: unitKey() normalises (and counts) rotations, cleanKeys() drops non-finite ones.
glm::dquat toGlm(const aiQuaternion& q) {
    return {q.w, q.x, q.y, q.z};  // aiQuaternion and glm both take (w, x, y, z)
}

// Rotation keys become unit; those further than kRotationUnitTolerance from it are counted
// in `nonUnit`, the first named. A zero one is the identity: Assimp 5.2.5 hands zeros for
// glTF's normalised-integer rotations, which the glTF sampler reader replaces afterwards
// (gltf_animation.h), and with them these counts.
void unitKey(glm::dvec3&, DroppedKeys&, const std::string&, unsigned) {}
void unitKey(glm::dquat& q, DroppedKeys& nonUnit, const std::string& where, unsigned key) {
    const double len = glm::length(q);
    if (std::abs(len - 1.0) > kRotationUnitTolerance && nonUnit.count++ == 0) {
        nonUnit.first = where + " key " + std::to_string(key);
        nonUnit.length = len;
    }
    q = len > 1e-12 ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x + v.y + v.z);
}
bool finite(const glm::dquat& q) {
    return std::isfinite(q.x + q.y + q.z + q.w);
}

// Scale keys with a negative component (mirroring), counted with the first named; zero
// components are core::buildClip()'s warning.
void countNonPositiveScales(const VecChannel& scale, const std::string& where, DroppedKeys& found) {
    for (size_t i = 0; i < scale.values.size(); ++i) {
        const glm::dvec3& s = scale.values[i];
        if ((s.x < 0.0 || s.y < 0.0 || s.z < 0.0) && found.count++ == 0)
            found.first = where + "scale key " + std::to_string(i);
    }
}

// Copies keys (times in ticks), dropping non-finite ones into `dropped` and normalising
// rotations (unitKey()); sorts them when times do not increase (bad-inputs 42), keeping the
// last of equal times. True when it reordered.
template <class Key, class V>
bool cleanKeys(const Key* keys, unsigned count, core::Channel<V>& out, DroppedKeys& dropped,
               DroppedKeys& nonUnit, const std::string& where) {
    std::vector<std::pair<double, V>> k;
    for (unsigned i = 0; keys && i < count; ++i) {
        V v = toGlm(keys[i].mValue);
        if (std::isfinite(keys[i].mTime) && finite(v)) {
            unitKey(v, nonUnit, where, i);
            k.emplace_back(keys[i].mTime, v);
        } else if (dropped.count++ == 0) {
            dropped.first = where + " key " + std::to_string(i) +
                            (std::isfinite(keys[i].mTime) ? " (value)" : " (time)");
        }
    }
    bool sorted = true;
    for (size_t i = 1; i < k.size(); ++i) sorted = sorted && k[i].first > k[i - 1].first;
    if (!sorted)
        std::stable_sort(k.begin(), k.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [time, value] : k) {
        if (!out.times.empty() && out.times.back() == time) {
            out.values.back() = value;
            continue;
        }
        out.times.push_back(time);
        out.values.push_back(value);
    }
    return !sorted;
}

// The first usable channel of every node (bad-inputs 38, 41: absent nodes, no keys and
// repeats are skipped with one warning), times in ticks.
std::vector<NodeChannels> channelsOf(const aiAnimation& anim, const NodeTable& nodes,
                                     ClipReport& clip, core::Report& report,
                                     const std::string& file) {
    std::vector<NodeChannels> out;
    std::unordered_set<int> seen;
    std::string firstMissing;
    DroppedKeys nonPositive;
    for (unsigned c = 0; anim.mChannels && c < anim.mNumChannels; ++c) {
        const aiNodeAnim* ch = anim.mChannels[c];
        const int node = ch ? nodes.find(ch->mNodeName.C_Str()) : -1;
        const bool hasKeys =
            ch && (ch->mNumPositionKeys + ch->mNumRotationKeys + ch->mNumScalingKeys) > 0;
        if (node < 0 || !hasKeys || !seen.insert(node).second) {
            if (ch && node < 0 && firstMissing.empty()) firstMissing = ch->mNodeName.C_Str();
            ++clip.channelsSkipped;
            continue;
        }
        NodeChannels n;
        n.node = node;
        const std::string name = "node '" + core::boundedMessage(ch->mNodeName.C_Str()) + "', ";
        DroppedKeys unused;  // translations and scales need no normalising
        bool reordered = cleanKeys(ch->mPositionKeys, ch->mNumPositionKeys, n.translation,
                                   n.dropped[0], unused, name + "translation");
        reordered |= cleanKeys(ch->mRotationKeys, ch->mNumRotationKeys, n.rotation, n.dropped[1],
                               n.nonUnit, name + "rotation");
        reordered |= cleanKeys(ch->mScalingKeys, ch->mNumScalingKeys, n.scale, n.dropped[2], unused,
                               name + "scale");
        countNonPositiveScales(n.scale, name, nonPositive);
        clip.keysReordered += reordered ? 1 : 0;
        out.push_back(std::move(n));
    }
    const std::string at = "clip '" + clip.name + "': ";
    if (clip.channelsSkipped > 0)
        report.warning(
            file, 0,
            at + std::to_string(clip.channelsSkipped) +
                " channels skipped (absent node, no keys or repeated)" +
                (firstMissing.empty() ? "" : "; first absent node: '" + firstMissing + "'"));
    if (clip.keysReordered > 0)
        report.warning(file, 0,
                       at + "key times of " + std::to_string(clip.keysReordered) +
                           " channels were not increasing and were sorted");
    if (nonPositive.count > 0)
        report.warning(
            file, 0,
            at + std::to_string(nonPositive.count) +
                " scale keys are negative (the joint is mirrored); first: " + nonPositive.first);
    clip.channels = static_cast<int>(out.size());
    return out;
}

// Ticks to seconds. Times that become equal (absurd tick rates) keep the last key.
template <class V>
void toSeconds(core::Channel<V>& c, double ticksPerSecond) {
    for (double& t : c.times) t /= ticksPerSecond;
    dropRepeatedTimes(c);
}

// The file's own channels (glTF samplers) replace Assimp's of the same node and path.
void applyFileChannels(const std::vector<FileChannel>& fileChannels, const NodeTable& nodes,
                       std::vector<NodeChannels>& channels, ClipReport& clip) {
    for (const FileChannel& f : fileChannels) {
        const int node = nodes.find(f.node);
        if (node < 0) continue;
        auto it = std::find_if(channels.begin(), channels.end(),
                               [&](const NodeChannels& n) { return n.node == node; });
        if (it == channels.end()) continue;  // Assimp skipped the node's channel: so do we
        // What the reader found in the file's keys replaces what cleaning found in Assimp's.
        const DroppedKeys dropped{f.droppedKeys, f.firstDropped, 0.0};
        switch (f.path) {
            case ChannelPath::Translation:
                it->translation = f.vector;
                it->dropped[0] = dropped;
                break;
            case ChannelPath::Rotation:
                it->rotation = f.rotation;
                it->dropped[1] = dropped;
                it->nonUnit = {f.nonUnitKeys, f.firstNonUnit, f.firstNonUnitLength};
                break;
            case ChannelPath::Scale:
                it->scale = f.vector;
                it->dropped[2] = dropped;
                break;
        }
        ++clip.channelsReadFromFile;
    }
}

void addTo(DroppedKeys& all, const DroppedKeys& d) {
    if (d.count > 0 && all.count == 0) {
        all.first = d.first;
        all.length = d.length;
    }
    all.count += d.count;
}

// One warning each for the keys dropped and the rotations normalised in the clip's
// channels (Assimp's, or the file's where they replace them), counted in `clip`.
void warnDroppedKeys(const std::vector<NodeChannels>& channels, ClipReport& clip,
                     core::Report& report, const std::string& file) {
    DroppedKeys all, nonUnit;
    for (const NodeChannels& n : channels) {
        for (const DroppedKeys& d : n.dropped) addTo(all, d);
        addTo(nonUnit, n.nonUnit);
    }
    clip.keysDropped = all.count;
    clip.nonUnitRotationKeys = nonUnit.count;
    const std::string at = "clip '" + clip.name + "': ";
    if (all.count > 0)
        report.warning(
            file, 0,
            at + std::to_string(all.count) + " keys dropped (not finite); first: " + all.first);
    if (nonUnit.count > 0)
        report.warning(file, 0,
                       at + std::to_string(nonUnit.count) + " rotation keys are not unit (length " +
                           shortNumber(nonUnit.length) + "); normalised; first: " + nonUnit.first);
}

template <class F>
void forEachChannel(std::vector<NodeChannels>& channels, F&& f) {
    for (NodeChannels& n : channels) {
        f(n.translation);
        f(n.rotation);
        f(n.scale);
    }
}

// First and last key of the channels that change over time (a lone key is a constant, as
// in Assimp's own evaluation). False when there is none (a static pose).
bool keySpan(std::vector<NodeChannels>& channels, double& start, double& end) {
    start = INFINITY;
    end = -INFINITY;
    forEachChannel(channels, [&](const auto& c) {
        if (c.times.size() < 2) return;
        start = std::min(start, c.times.front());
        end = std::max(end, c.times.back());
    });
    return start <= end;
}

// Clip time 0 at `start`; lone keys are constants, at 0.
template <class V>
void shiftTimes(core::Channel<V>& c, double start) {
    if (c.times.size() == 1)
        c.times[0] = 0.0;
    else
        for (double& t : c.times) t = std::max(0.0, t - start);
    dropRepeatedTimes(c);
}

// The node hierarchy the joints need: each joint's node and its ancestors, parents first;
// joints without node become roots at their bind world transform. `clipNodeOf` maps table
// indices to clip nodes (-1: pruned).
std::vector<core::ClipNode> hierarchyFor(const NodeTable& nodes, const JointSet& joints,
                                         std::vector<int>& jointNodes,
                                         std::vector<int>& clipNodeOf) {
    std::vector<bool> needed(static_cast<size_t>(nodes.count()), false);
    for (const int n : joints.node)
        for (int p = n; p >= 0 && !needed[size_t(p)]; p = nodes.parents[size_t(p)])
            needed[size_t(p)] = true;
    std::vector<core::ClipNode> out;
    clipNodeOf.assign(needed.size(), -1);
    for (size_t n = 0; n < needed.size(); ++n) {
        if (!needed[n]) continue;
        clipNodeOf[n] = static_cast<int>(out.size());
        const int parent = nodes.parents[n];
        out.push_back({nodes.names[n],
                       parent < 0 ? -1 : clipNodeOf[size_t(parent)],
                       decomposeTransform(nodes.restLocal[n]),
                       {},
                       {},
                       {}});
    }
    jointNodes.resize(joints.node.size());
    for (size_t j = 0; j < joints.node.size(); ++j) {
        if (const int n = joints.node[j]; n >= 0) {
            jointNodes[j] = clipNodeOf[size_t(n)];
            continue;
        }
        jointNodes[j] = static_cast<int>(out.size());
        out.push_back(
            {joints.skeleton.names[j], -1, decomposeTransform(joints.bind[j]), {}, {}, {}});
    }
    return out;
}

void countInterpolation(const core::ClipNode& n, ClipReport& clip) {
    for (const core::ChannelInterpolation i :
         {n.translation.interpolation, n.rotation.interpolation, n.scale.interpolation}) {
        clip.stepChannels += i == core::ChannelInterpolation::Step ? 1 : 0;
        clip.cubicSplineChannels += i == core::ChannelInterpolation::CubicSpline ? 1 : 0;
    }
}

// Moves the channels onto the clip's nodes (channels of pruned nodes drive no joint).
void attachChannels(std::vector<NodeChannels>& channels, const std::vector<int>& clipNodeOf,
                    std::vector<core::ClipNode>& out, ClipReport& clip) {
    for (NodeChannels& c : channels) {
        const int n = clipNodeOf[size_t(c.node)];
        if (n < 0) continue;
        core::ClipNode& node = out[size_t(n)];
        node.translation = std::move(c.translation);
        node.rotation = std::move(c.rotation);
        node.scale = std::move(c.scale);
        countInterpolation(node, clip);
    }
    describeScale(out, clip);
}

}  // namespace

core::LocalTransform decomposeTransform(const glm::dmat4& m) {
    core::LocalTransform l;
    l.translation = glm::dvec3(m[3]);
    glm::dmat3 r(m);
    l.scale = {glm::length(r[0]), glm::length(r[1]), glm::length(r[2])};
    if (glm::determinant(r) < 0.0) l.scale = -l.scale;
    for (int c = 0; c < 3; ++c)
        if (l.scale[c] != 0.0 && std::isfinite(l.scale[c]))
            r[c] /= l.scale[c];
        else
            r[c] = glm::dvec3(0.0);
    const glm::dquat q = glm::quat_cast(r);
    const double len = glm::length(q);
    l.rotation = std::isfinite(len) && len > 1e-12 ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
    // A node matrix with NaN or Inf (Assimp's validation lets it through) must not fail the
    // whole clip: its broken parts stand still.
    if (!finite(l.translation)) l.translation = glm::dvec3(0.0);
    if (!finite(l.scale)) l.scale = glm::dvec3(1.0);
    return l;
}

std::optional<core::Animation> clipFromAnimation(const aiAnimation& anim, const NodeTable& nodes,
                                                 const JointSet& joints,
                                                 const ImportOptions& options,
                                                 const std::vector<FileChannel>* fileChannels,
                                                 ClipReport& clip, core::Report& report,
                                                 const std::string& file) {
    std::vector<NodeChannels> channels = channelsOf(anim, nodes, clip, report, file);
    if (channels.empty()) {
        report.warning(file, 0, "clip '" + clip.name + "' has no usable channel; skipped");
        return std::nullopt;
    }
    // Timing (bad-inputs 39): 0 or non-finite ticks per second means unknown.
    const bool tpsKnown = std::isfinite(anim.mTicksPerSecond) && anim.mTicksPerSecond > 0.0;
    const double tps = tpsKnown ? anim.mTicksPerSecond : options.defaultTicksPerSecond;
    clip.ticksPerSecond = tps;
    clip.ticksPerSecondGuessed = !tpsKnown;
    clip.fileDurationTicks = anim.mDuration;
    forEachChannel(channels, [&](auto& c) { toSeconds(c, tps); });
    if (fileChannels) applyFileChannels(*fileChannels, nodes, channels, clip);
    warnDroppedKeys(channels, clip, report, file);
    double start = 0.0, end = 0.0;
    if (!keySpan(channels, start, end)) start = end = 0.0;  // only lone keys: a static pose
    clip.startTicks = start * tps;
    clip.endTicks = end * tps;
    clip.durationSeconds = end - start;
    if (!checkClipLength(clip, report, file)) return std::nullopt;
    forEachChannel(channels, [&](auto& c) { shiftTimes(c, start); });

    core::RawClip raw;
    raw.name = clip.name;
    raw.duration = clip.durationSeconds;
    raw.ticksPerSecond = tps;
    std::vector<int> clipNodeOf;
    raw.nodes = hierarchyFor(nodes, joints, raw.jointNodes, clipNodeOf);
    attachChannels(channels, clipNodeOf, raw.nodes, clip);
    clip.nodes = static_cast<int>(raw.nodes.size());
    raw.keyRate = chooseKeyRate(raw, options, clip, report, file);
    std::optional<core::Animation> built = core::buildClip(std::move(raw), report, file);
    if (built) clip.keyCount = built->frameCount();
    return built;
}

}  // namespace import::internal
