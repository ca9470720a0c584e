// glTF 2.0 animation channels (specification 3.11 "Animations") for the samplers Assimp
// 5.2.5 reads wrong. Its glTF importer copies each sampler's key values only (the middle
// value of each CUBICSPLINE triple), drops the interpolation, and memcpy's the output as
// floats whatever its component type; names a node by its name, or "nodes[N]" without one;
// and keeps the animations in file order. So a channel is found again by (animation index,
// node name, path).
#include "import/internal/gltf_animation.h"

#include <cmath>
#include <map>

#include "import/internal/gltf_container.h"

namespace import::internal {
namespace {

using gltf::Json;

// The names Assimp gives the file's nodes; names held by several nodes are ambiguous.
std::vector<std::string> assimpNodeNames(const Json& root, std::map<std::string, int>& uses) {
    std::vector<std::string> names;
    const auto nodes = root.find("nodes");
    if (nodes == root.end() || !nodes->is_array()) return names;
    for (size_t i = 0; i < nodes->size(); ++i) {
        const Json& n = (*nodes)[i];
        const auto name = n.is_object() ? n.find("name") : n.end();
        std::string s =
            name != n.end() && name->is_string() ? name->get<std::string>() : std::string();
        names.push_back(s.empty() ? "nodes[" + std::to_string(i) + "]" : s);
        ++uses[names.back()];
    }
    return names;
}

std::optional<ChannelPath> pathOf(const Json& target) {
    const auto p = target.find("path");
    if (p == target.end() || !p->is_string()) return std::nullopt;
    const std::string s = p->get<std::string>();
    if (s == "translation") return ChannelPath::Translation;
    if (s == "rotation") return ChannelPath::Rotation;
    if (s == "scale") return ChannelPath::Scale;
    return std::nullopt;  // "weights" (morph targets) and extensions: not ours
}

std::optional<core::ChannelInterpolation> interpolationOf(const Json& sampler) {
    const auto i = sampler.find("interpolation");
    if (i == sampler.end()) return core::ChannelInterpolation::Linear;  // the default
    const std::string s = i->is_string() ? i->get<std::string>() : std::string();
    if (s == "LINEAR") return core::ChannelInterpolation::Linear;
    if (s == "STEP") return core::ChannelInterpolation::Step;
    if (s == "CUBICSPLINE") return core::ChannelInterpolation::CubicSpline;
    return std::nullopt;
}

// Key times: SCALAR FLOAT, finite and strictly increasing (glTF 2.0 3.11.2).
bool readTimes(const gltf::Accessor& a, std::vector<double>& times, std::string& problem) {
    if (a.components != 1 || a.componentType != 5126) {
        problem = "input is not a SCALAR FLOAT accessor";
        return false;
    }
    times.resize(a.count);
    for (size_t k = 0; k < a.count; ++k) {
        times[k] = a.value(k, 0);
        if (!std::isfinite(times[k]) || (k > 0 && !(times[k] > times[k - 1]))) {
            problem = "key " + std::to_string(k) + ": time is not finite and increasing";
            return false;
        }
    }
    return true;
}

const char* pathName(ChannelPath p) {
    return p == ChannelPath::Translation ? "translation"
           : p == ChannelPath::Rotation  ? "rotation"
                                         : "scale";
}

// A rotation key (not a tangent) becomes unit; one further than the tolerance from it is
// counted, the first named, as clip_builder.cpp does for Assimp's keys (a zero one: the
// identity).
void unitRotation(glm::dquat& q, size_t key, bool quantised, FileChannel& out) {
    const double len = glm::length(q);
    const double tolerance = quantised ? kQuantisedRotationUnitTolerance : kRotationUnitTolerance;
    if (std::abs(len - 1.0) > tolerance && out.nonUnitKeys++ == 0) {
        out.firstNonUnit =
            "node '" + core::boundedMessage(out.node) + "', rotation key " + std::to_string(key);
        out.firstNonUnitLength = len;
    }
    q = len > 1e-12 ? q / len : glm::dquat(1.0, 0.0, 0.0, 0.0);
}

// Leaves out the keys marked in `bad` (times and their 1 or 3 values).
template <class V>
void dropKeys(core::Channel<V>& c, std::vector<double>& times, const std::vector<bool>& bad,
              size_t per) {
    size_t kept = 0;
    for (size_t k = 0; k < bad.size(); ++k) {
        if (bad[k]) continue;
        times[kept] = times[k];
        for (size_t i = 0; i < per; ++i) c.values[kept * per + i] = c.values[k * per + i];
        ++kept;
    }
    times.resize(kept);
    c.values.resize(kept * per);
}

// Output: VEC3 FLOAT for translation and scale; VEC4 FLOAT or normalised (u)byte / (u)short
// for rotation (glTF 2.0 3.11.3). `count` values (keys, x3 for CUBICSPLINE). A key with a
// value that is not finite is left out (counted and named in `out`, as cleaning does with
// Assimp's keys); rotation keys are made unit (unitRotation()).
bool readValues(const gltf::Accessor& a, size_t count, FileChannel& out, std::string& problem) {
    const bool rotation = out.path == ChannelPath::Rotation;
    const bool intRotation =
        rotation && a.normalized && a.componentType >= 5120 && a.componentType <= 5123;
    if (a.components != (rotation ? 4 : 3) || (a.componentType != 5126 && !intRotation)) {
        problem = rotation ? "rotation output is not VEC4 float or normalised integer"
                           : "output is not VEC3 FLOAT";
        return false;
    }
    if (a.count != count) {
        problem =
            "output has " + std::to_string(a.count) + " values, expected " + std::to_string(count);
        return false;
    }
    const size_t per = out.vector.interpolation == core::ChannelInterpolation::CubicSpline ? 3 : 1;
    std::vector<bool> bad(a.count / per, false);
    for (size_t e = 0; e < a.count; ++e) {
        const double x = a.value(e, 0), y = a.value(e, 1), z = a.value(e, 2),
                     w = rotation ? a.value(e, 3) : 0.0;
        if (!std::isfinite(x + y + z + w) && !bad[e / per]) {
            bad[e / per] = true;
            if (out.droppedKeys++ == 0)
                out.firstDropped = "node '" + core::boundedMessage(out.node) + "', " +
                                   pathName(out.path) + " key " + std::to_string(e / per) +
                                   " (value)";
        }
        if (!rotation) {
            out.vector.values.emplace_back(x, y, z);
            continue;
        }
        glm::dquat q(w, x, y, z);  // glTF stores x, y, z, w
        // Cubic-spline tangents, every first and third value of a triple, are not rotations.
        if (per == 1 || e % 3 == 1)
            if (!bad[e / per]) unitRotation(q, e / per, intRotation, out);
        out.rotation.values.push_back(q);
    }
    if (out.droppedKeys > 0) {
        if (rotation)
            dropKeys(out.rotation, out.vector.times, bad, per);
        else
            dropKeys(out.vector, out.vector.times, bad, per);
    }
    return true;
}

// One channel when Assimp reads its sampler wrong (nullopt, no problem, when it reads it
// right or the channel is not a node transform); nullopt with `problem` when it is broken.
// `note` says what was substituted when the channel is read otherwise than it says.
std::optional<FileChannel> readChannel(gltf::Document& doc, const Json& animation,
                                       const Json& channel, const std::vector<std::string>& names,
                                       const std::map<std::string, int>& uses, std::string& problem,
                                       std::string& note) {
    const auto target = channel.find("target");
    if (target == channel.end() || !target->is_object()) return std::nullopt;
    const std::optional<ChannelPath> path = pathOf(*target);
    const std::optional<std::uint64_t> node = gltf::unsignedMember(*target, "node");
    if (!path || !node) return std::nullopt;
    const std::optional<std::uint64_t> s = gltf::unsignedMember(channel, "sampler");
    const Json* sampler = s ? gltf::element(animation, "samplers", *s) : nullptr;
    const std::optional<core::ChannelInterpolation> interpolation =
        sampler ? interpolationOf(*sampler) : std::nullopt;
    const auto input = sampler ? gltf::unsignedMember(*sampler, "input") : std::nullopt;
    const auto output = sampler ? gltf::unsignedMember(*sampler, "output") : std::nullopt;
    if (*node >= names.size() || !interpolation || !input || !output) {
        problem = "node, sampler or interpolation is invalid";
        return std::nullopt;
    }
    // What Assimp reads right stays Assimp's: LINEAR with FLOAT values.
    const Json* outputJson = gltf::element(doc.root(), "accessors", *output);
    const auto outputType =
        outputJson ? gltf::unsignedMember(*outputJson, "componentType") : std::nullopt;
    if (*interpolation == core::ChannelInterpolation::Linear && outputType == 5126u)
        return std::nullopt;
    std::optional<gltf::Accessor> out = doc.accessor(*output, problem);
    if (!out) return std::nullopt;
    if (uses.at(names[*node]) > 1) {
        problem = "node name '" + names[*node] + "' is not unique";
        return std::nullopt;
    }
    const std::optional<gltf::Accessor> in = doc.accessor(*input, problem);
    FileChannel c;
    c.node = names[*node];
    c.path = *path;
    if (!in || !readTimes(*in, c.vector.times, problem)) return std::nullopt;
    c.vector.interpolation = c.rotation.interpolation = *interpolation;
    // CUBICSPLINE without tangents (one value per key, not three): Assimp 5.2.5 reads every
    // third value from the second on, past the end. The values are the keys: read as LINEAR.
    if (*interpolation == core::ChannelInterpolation::CubicSpline &&
        out->count == c.vector.times.size()) {
        c.vector.interpolation = c.rotation.interpolation = core::ChannelInterpolation::Linear;
        note = "CUBICSPLINE output has " + std::to_string(out->count) + " values for " +
               std::to_string(out->count) + " keys (" + std::to_string(3 * out->count) +
               " needed: no tangents); read as LINEAR";
    }
    const size_t per = c.vector.interpolation == core::ChannelInterpolation::CubicSpline ? 3 : 1;
    if (!readValues(*out, c.vector.times.size() * per, c, problem)) return std::nullopt;
    if (c.path == ChannelPath::Rotation) c.rotation.times = std::move(c.vector.times);
    return c;
}

// "animation 0 'wave', channel 1 (node 'hip', rotation)": names and target where the file
// has them.
std::string channelLabel(const Json& animation, size_t a, const Json& channel, size_t k,
                         const std::vector<std::string>& names) {
    std::string s = "animation " + std::to_string(a);
    const auto name = animation.find("name");
    if (name != animation.end() && name->is_string())
        s += " '" + core::boundedMessage(name->get<std::string>()) + "'";
    s += ", channel " + std::to_string(k);
    const auto target = channel.is_object() ? channel.find("target") : channel.end();
    if (target == channel.end() || !target->is_object()) return s;
    const std::optional<std::uint64_t> node = gltf::unsignedMember(*target, "node");
    const std::optional<ChannelPath> path = pathOf(*target);
    if (node && *node < names.size() && path)
        s += " (node '" + core::boundedMessage(names[*node]) + "', " + pathName(*path) + ")";
    return s;
}

}  // namespace

std::optional<std::vector<std::vector<FileChannel>>> readGltfChannels(
    const std::filesystem::path& path, core::Report& report, const std::string& file) {
    std::string problem;
    std::optional<gltf::Document> doc = gltf::Document::read(path, problem);
    if (!doc) {
        report.warning(file, 0,
                       "glTF animation samplers cannot be read (" + problem +
                           "): STEP and CUBICSPLINE channels are read as linear");
        return std::nullopt;
    }
    std::map<std::string, int> uses;
    const std::vector<std::string> names = assimpNodeNames(doc->root(), uses);
    std::vector<std::vector<FileChannel>> out;
    const auto animations = doc->root().find("animations");
    if (animations == doc->root().end() || !animations->is_array()) return out;
    int failed = 0;
    std::string first;
    for (size_t a = 0; a < animations->size(); ++a) {
        out.emplace_back();
        const Json& animation = (*animations)[a];
        const auto channels = animation.is_object() ? animation.find("channels") : animation.end();
        if (channels == animation.end() || !channels->is_array()) continue;
        for (size_t k = 0; k < channels->size(); ++k) {
            problem.clear();
            std::string note;
            const Json& channel = (*channels)[k];
            std::optional<FileChannel> c =
                channel.is_object()
                    ? readChannel(*doc, animation, channel, names, uses, problem, note)
                    : std::nullopt;
            if (c) out.back().push_back(std::move(*c));
            if (!note.empty())
                report.warning(file, 0,
                               channelLabel(animation, a, channel, k, names) + ": " + note);
            if (problem.empty()) continue;
            if (failed++ == 0)
                first = channelLabel(animation, a, channel, k, names) + ": " + problem;
        }
    }
    if (failed > 0)
        report.warning(file, 0,
                       std::to_string(failed) +
                           " glTF animation channels cannot be read from the file (first: " +
                           first + "): Assimp's keys are used for them (linear)");
    return out;
}

}  // namespace import::internal
