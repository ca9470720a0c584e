#include "app/cli/clip_analysis.h"

#include <map>

#include "app/cli/backend_set.h"
#include "core/analysis/deformation_difference.h"
#include "core/analysis/joint_curves.h"
#include "core/sampling.h"

namespace cli {
namespace {

// Backends made once per name, for every clip that uses them.
class BackendCache {
public:
    explicit BackendCache(const core::Character& character) : m_character(character) {}
    core::SkinningBackend* get(const core::BackendInfo& info, std::string& error) {
        auto it = m_made.find(info.name);
        if (it != m_made.end()) return it->second;
        core::SkinningBackend* backend = m_set.add(info, m_character, error);
        if (backend) m_made[info.name] = backend;
        return backend;
    }

private:
    const core::Character& m_character;
    BackendSet m_set;
    std::map<std::string, core::SkinningBackend*> m_made;
};

bool accepts(const core::BackendInfo& info, const core::Character& c, const core::Animation& clip,
             core::Report& report) {
    return info.module->accepts(c, report) && core::acceptsClip(*info.module, c, clip, report);
}

// The default linear blend backend for `clip`: the seed formula where it is exact, else the
// matrix palette. nullptr with `why` set when neither accepts the character and clip.
const core::BackendInfo* defaultBackend(const core::Character& c, const core::Animation& clip,
                                        std::string& why) {
    core::Report report;
    for (const char* name : {"cpu-lbs-seed", "cpu-lbs-palette"}) {
        const core::BackendInfo* info = findBackend(name, why);
        if (info && accepts(*info, c, clip, report)) return info;
    }
    why = "no linear blend backend accepts the clip: " + report.text();
    while (!why.empty() && why.back() == '\n') why.pop_back();
    return nullptr;
}

// The collapse check of `clip` under `backend` at every scan time.
bool collapseCheck(const core::Character& c, const core::Animation& clip,
                   core::SkinningBackend& backend, ClipAnalysis& a, std::string& error) {
    core::CollapseTracker tracker(c, *backend.info().module);
    const std::vector<double> times = core::scanTimes(clip, true);
    const core::SampleOptions options;  // as the viewport plays it: looping, slerp, local
    core::Pose pose;
    std::vector<glm::vec3> positions(static_cast<size_t>(c.mesh.vertexCount()));
    for (double t : times) {
        core::sample(clip, t, options, pose);
        if (!backend.skin(pose, positions, {})) {
            error = "backend " + backend.info().name + " failed to skin '" + clip.name() + "'";
            return false;
        }
        tracker.add(t, pose, positions);
    }
    a.scanTimes = static_cast<int>(times.size());
    a.findings = tracker.findings();
    for (const core::CollapseFinding& f : a.findings)
        a.findingTexts.push_back(core::formatFinding(c, f));
    return true;
}

}  // namespace

bool analyseClips(const core::Character& character,
                  const std::vector<const core::Animation*>& clips,
                  const std::optional<std::string>& backend, std::vector<ClipAnalysis>& out,
                  std::string& error) {
    const core::BackendInfo* named = backend ? findBackend(*backend, error) : nullptr;
    if (backend && !named) return false;
    BackendCache cache(character);
    for (const core::Animation* clip : clips) {
        ClipAnalysis a;
        a.clip = clip->name();
        a.curveWarnings = core::curveWarnings(*clip, character.skeleton.names());
        const core::BackendInfo* info = named;
        core::Report report;
        if (named && !core::acceptsClip(*named->module, character, *clip, report)) {
            error = report.text();
            return false;
        }
        if (!named) info = defaultBackend(character, *clip, a.notRun);
        if (info) {
            a.backend = info->name;
            a.method = info->module->label;
            core::SkinningBackend* b = cache.get(*info, error);
            if (!b || !collapseCheck(character, *clip, *b, a, error)) return false;
        }
        out.push_back(std::move(a));
    }
    return true;
}

}  // namespace cli
