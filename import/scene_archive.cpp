// The scene archive: little-endian raw values (both sides are the same build on the same
// machine), strings and vectors prefixed by their element count. One field list per type,
// shared by the writer and the reader (`fields(archive, object)`), so the two cannot drift.
#include "import/scene_archive.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <type_traits>

namespace import {
namespace {

constexpr std::uint32_t kMagic = 0x53534b41;  // "AKSS"
constexpr std::uint32_t kVersion = 4;  // 3: clips as channels, poses with scale; 4: first problems

class Writer {
public:
    explicit Writer(std::ofstream& out) : m_out(out) {}
    template <class T>
    void operator()(const T& v) {
        if constexpr (std::is_same_v<T, std::string>) {
            count(v.size());
            m_out.write(v.data(), std::streamsize(v.size()));
        } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
            (*this)(v.string());
        } else if constexpr (requires { v.has_value(); }) {
            (*this)(v.has_value());
            if (v) (*this)(*v);
        } else if constexpr (requires {
                                 v.data();
                                 v.size();
                             }) {
            count(v.size());
            if constexpr (std::is_trivially_copyable_v<typename T::value_type>)
                m_out.write(reinterpret_cast<const char*>(v.data()),
                            std::streamsize(v.size() * sizeof(typename T::value_type)));
            else
                for (const auto& e : v) (*this)(e);
        } else if constexpr (std::is_trivially_copyable_v<T>) {
            m_out.write(reinterpret_cast<const char*>(&v), sizeof v);
        } else {
            fields(*this, const_cast<T&>(v));
        }
    }
    bool ok() const { return bool(m_out); }

private:
    void count(std::size_t n) { (*this)(std::uint64_t(n)); }
    std::ofstream& m_out;
};

class Reader {
public:
    Reader(std::ifstream& in, std::uint64_t size) : m_in(in), m_size(size) {}
    template <class T>
    void operator()(T& v) {
        if (!m_ok) return;
        if constexpr (std::is_same_v<T, std::string>) {
            v.resize(count(1));
            m_in.read(v.data(), std::streamsize(v.size()));
        } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
            std::string s;
            (*this)(s);
            v = s;
        } else if constexpr (requires {
                                 v.has_value();
                                 v.emplace();
                             }) {
            bool has = false;
            (*this)(has);
            if (has) (*this)(v.emplace());
        } else if constexpr (requires {
                                 v.data();
                                 v.resize(1);
                             }) {
            using E = typename T::value_type;
            v.resize(count(std::is_trivially_copyable_v<E> ? sizeof(E) : 1));
            if constexpr (std::is_trivially_copyable_v<typename T::value_type>)
                m_in.read(reinterpret_cast<char*>(v.data()),
                          std::streamsize(v.size() * sizeof(typename T::value_type)));
            else
                for (auto& e : v) (*this)(e);
        } else if constexpr (std::is_trivially_copyable_v<T>) {
            m_in.read(reinterpret_cast<char*>(&v), sizeof v);
        } else {
            fields(*this, v);
        }
        m_ok = m_ok && bool(m_in);
    }
    bool ok() const { return m_ok && bool(m_in); }

private:
    // An element count, checked against the bytes left (each element takes at least
    // `minBytes`), so a damaged archive cannot ask for an absurd allocation.
    std::size_t count(std::size_t minBytes) {
        std::uint64_t n = 0;
        m_in.read(reinterpret_cast<char*>(&n), sizeof n);
        const std::streamoff at = m_in.tellg();
        if (!m_in || at < 0 || n > (m_size - std::uint64_t(at)) / minBytes) m_ok = false;
        return m_ok ? std::size_t(n) : 0;
    }
    std::ifstream& m_in;
    std::uint64_t m_size;
    bool m_ok = true;
};

// ---- field lists ----------------------------------------------------------------------

template <class A>
void fields(A& a, core::Diagnostic& d) {
    a(d.severity), a(d.file), a(d.line), a(d.message);
}
template <class A>
void fields(A& a, WeightReport& w) {
    a(w.influencesPerVertex), a(w.maxInfluencesFound), a(w.verticesNotSummingToOne);
    a(w.minWeightSum), a(w.maxWeightSum), a(w.unweightedVertices), a(w.zeroWeightsSkipped);
    a(w.invalidWeightsSkipped), a(w.invalidFacesSkipped), a(w.duplicateWeightsMerged);
    a(w.truncatedVertices), a(w.largestDroppedWeight), a(w.jointsWithoutInfluence);
    a(w.firstInvalidWeight);
}
template <class A>
void fields(A& a, ClipReport& c) {
    a(c.name), a(c.startTicks), a(c.endTicks), a(c.fileDurationTicks), a(c.ticksPerSecond);
    a(c.ticksPerSecondGuessed), a(c.durationSeconds), a(c.keyRate), a(c.keyRateFromKeys);
    a(c.keyCount), a(c.channels), a(c.channelsSkipped), a(c.keysReordered), a(c.nodes);
    a(c.stepChannels), a(c.cubicSplineChannels), a(c.channelsReadFromFile), a(c.scaledNodes);
    a(c.firstScaledNode), a(c.nonUniformScale), a(c.keysDropped), a(c.nonUnitRotationKeys);
}
template <class A>
void fields(A& a, ImportReport& r) {
    a(r.format), a(r.meshes), a(r.vertices), a(r.faces), a(r.polygonsAboveTriangles);
    a(r.nonConvexPolygons), a(r.joints), a(r.bones), a(r.nodeJoints), a(r.rigidMeshes);
    a(r.singularOffsets), a(r.bonesWithoutNode), a(r.renamedJoints), a(r.weights);
    a(r.bindResidual), a(r.skinnedMeshTransformIgnored), a(r.ignored), a(r.clips);
    a(r.upAxis), a(r.upAxisSign), a(r.unitScaleFactor), a(r.texture), a(r.axisNote);
    a(r.approximations), a(r.formatNotes), a(r.firstSingularOffset), a(r.firstBoneWithoutNode);
}
template <class A>
void fields(A& a, ImportedTexture& t) {
    a(t.reference), a(t.file), a(t.encoded), a(t.formatHint), a(t.width), a(t.height), a(t.rgba);
}
template <class A>
void fields(A& a, core::RawSkeleton& s) {
    a(s.names), a(s.parents);
}
template <class A>
void fields(A& a, core::RawMesh& m) {
    a(m.positions), a(m.uvs), a(m.influencesPerVertex), a(m.influences), a(m.faceSizes);
    a(m.faceIndices);
}
template <class A>
void fields(A& a, core::Pose& p) {
    a(p.positions), a(p.orientations), a(p.scales);
}
// Channels and nodes as core::buildClip() takes them: times and values (tangents
// included) bit for bit; LocalTransform is plain doubles.
template <class A, class V>
void fields(A& a, core::Channel<V>& c) {
    a(c.interpolation), a(c.times), a(c.values);
}
template <class A>
void fields(A& a, core::ClipNode& n) {
    a(n.name), a(n.parent), a(n.rest), a(n.translation), a(n.rotation), a(n.scale);
}
template <class A>
void fields(A& a, core::RawClip& c) {
    a(c.name), a(c.duration), a(c.keyRate), a(c.ticksPerSecond), a(c.nodes), a(c.jointNodes);
}

// The scene in raw (editable, serialisable) form.
struct RawScene {
    bool hasCharacter = false;
    std::string name;
    core::RawSkeleton skeleton;
    core::RawMesh mesh;
    core::Pose bindPose;
    core::RawSkeleton animationSkeleton;
    core::Pose animationRestPose;
    std::vector<core::RawClip> clips;
    std::optional<ImportedTexture> texture;
    ImportReport report;
};
template <class A>
void fields(A& a, RawScene& s) {
    a(s.hasCharacter), a(s.name), a(s.skeleton), a(s.mesh), a(s.bindPose);
    a(s.animationSkeleton), a(s.animationRestPose), a(s.clips), a(s.texture), a(s.report);
}

RawScene toRaw(const ImportedScene& scene) {
    RawScene raw;
    if (scene.character) {
        raw.hasCharacter = true;
        raw.name = scene.character->name;
        raw.skeleton = scene.character->skeleton.toRaw();
        raw.mesh = scene.character->mesh.toRaw();
        raw.bindPose = scene.character->bindPose;
    }
    if (scene.animationSkeleton.jointCount() > 0)
        raw.animationSkeleton = scene.animationSkeleton.toRaw();
    raw.animationRestPose = scene.animationRestPose;
    for (const core::Animation& clip : scene.clips) raw.clips.push_back(clip.toRawClip());
    raw.texture = scene.texture;
    raw.report = scene.report;
    return raw;
}

// Rebuilds the core objects; their builders' diagnostics go to `scratch` (the objects
// were valid when written, so a problem means a damaged archive).
// A pose's scales are none or one per joint (core assumes it; the archive may be damaged).
bool scalesFit(const core::Pose& p) {
    return p.scales.empty() || p.scales.size() == p.positions.size();
}

// Interpolation values core knows (core::buildClip() checks everything else).
bool interpolationsKnown(const core::RawClip& c) {
    auto known = [](core::ChannelInterpolation i) {
        return i == core::ChannelInterpolation::Step || i == core::ChannelInterpolation::Linear ||
               i == core::ChannelInterpolation::CubicSpline;
    };
    for (const core::ClipNode& n : c.nodes)
        if (!known(n.translation.interpolation) || !known(n.rotation.interpolation) ||
            !known(n.scale.interpolation))
            return false;
    return true;
}

std::optional<ImportedScene> fromRaw(RawScene raw, core::Report& scratch) {
    if (!scalesFit(raw.bindPose) || !scalesFit(raw.animationRestPose)) {
        scratch.error({}, 0, "a pose's scales do not match its joints");
        return std::nullopt;
    }
    ImportedScene scene;
    if (raw.hasCharacter) {
        std::optional<core::Skeleton> skeleton = core::buildSkeleton(raw.skeleton, scratch);
        if (!skeleton) return std::nullopt;
        const int joints = skeleton->jointCount();
        std::optional<core::SkinnedMesh> mesh =
            core::buildMesh(std::move(raw.mesh), joints, scratch);
        if (!mesh) return std::nullopt;
        scene.character = core::buildCharacter(std::move(raw.name), std::move(*skeleton),
                                               std::move(*mesh), std::move(raw.bindPose), scratch);
        if (!scene.character) return std::nullopt;
        scene.character->bindPoseSource = core::BindPoseSource::Imported;
    }
    if (!raw.animationSkeleton.names.empty()) {
        std::optional<core::Skeleton> skeleton =
            core::buildSkeleton(raw.animationSkeleton, scratch);
        if (!skeleton) return std::nullopt;
        scene.animationSkeleton = std::move(*skeleton);
    }
    scene.animationRestPose = std::move(raw.animationRestPose);
    for (core::RawClip& clip : raw.clips) {
        if (!interpolationsKnown(clip)) {
            scratch.error({}, 0, "clip '" + clip.name + "': unknown interpolation");
            return std::nullopt;
        }
        std::optional<core::Animation> built = core::buildClip(std::move(clip), scratch);
        if (!built) return std::nullopt;
        scene.clips.push_back(std::move(*built));
    }
    scene.texture = std::move(raw.texture);
    scene.report = std::move(raw.report);
    return scene;
}

}  // namespace

bool writeSceneArchive(const std::filesystem::path& path, const ImportedScene* scene,
                       core::Report& diagnostics) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    Writer w(out);
    w(kMagic), w(kVersion);
    w(diagnostics.items());
    w(scene != nullptr);
    if (scene) w(toRaw(*scene));
    w(kMagic);  // end mark: a truncated file is detected
    out.flush();
    if (!w.ok()) {
        diagnostics.error(path.string(), 0, "cannot write the import result");
        return false;
    }
    return true;
}

std::optional<ImportedScene> readSceneArchive(const std::filesystem::path& path,
                                              const std::string& sourceFile, core::Report& report) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    Reader r(in, ec ? 0 : std::uint64_t(size));
    std::uint32_t magic = 0, version = 0, end = 0;
    r(magic), r(version);
    std::vector<core::Diagnostic> items;
    bool hasScene = false;
    RawScene raw;
    if (r.ok() && magic == kMagic && version == kVersion) {
        r(items), r(hasScene);
        if (hasScene) r(raw);
        r(end);
    }
    if (!r.ok() || end != kMagic) {
        report.error(sourceFile, 0,
                     "the import worker's result is incomplete or of another version");
        return std::nullopt;
    }
    core::Report scratch;
    std::optional<ImportedScene> scene;
    if (hasScene) {
        scene = fromRaw(std::move(raw), scratch);
        if (!scene) {
            report.error(sourceFile, 0,
                         "the import worker's result is damaged: " + scratch.firstError());
            return std::nullopt;
        }
    }
    for (core::Diagnostic& d : items)
        if (d.severity == core::Severity::Error)
            report.error(std::move(d.file), d.line, std::move(d.message));
        else
            report.warning(std::move(d.file), d.line, std::move(d.message));
    return scene;
}

}  // namespace import
