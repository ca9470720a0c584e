#include "app/cli/backend_set.h"

#include "app/cli/commands.h"
#if SKIN_HAVE_RENDER
#include "app/cli/gl_session.h"
#include "render/offscreen.h"
#endif

namespace cli {

#if !SKIN_HAVE_RENDER
}  // namespace cli
namespace render {
class OffscreenContext {};  // never made without render/: only CPU backends are registered
}  // namespace render
namespace cli {
#endif

const core::BackendInfo* findBackend(const std::string& name, std::string& error) {
    const core::BackendRegistry& registry = backendRegistry();
    if (const core::BackendInfo* info = registry.find(name)) return info;
    std::string names;
    for (const core::BackendInfo& b : registry.list()) names += " " + b.name;
    error = "unknown backend '" + name + "' (available:" + names + ")";
    return nullptr;
}

BackendSet::BackendSet() = default;

BackendSet::~BackendSet() {
    m_backends.clear();  // GPU backends release their GL objects with the context current
    m_context.reset();
}

core::SkinningBackend* BackendSet::add(const core::BackendInfo& info,
                                       const core::Character& character, std::string& error) {
#if SKIN_HAVE_RENDER
    if (info.device == core::SkinningDevice::Gpu && !m_context) {
        m_context = makeOffscreenContext(error);
        if (!m_context) return nullptr;
    }
#endif
    std::unique_ptr<core::SkinningBackend> backend = backendRegistry().create(info.name);
    if (!backend) {
        error = "backend " + info.name + " could not be created";
        return nullptr;
    }
    core::Report report;
    if (!backend->prepare(character, report)) {
        error = report.text();
        return nullptr;
    }
    m_backends.push_back(std::move(backend));
    return m_backends.back().get();
}

}  // namespace cli
