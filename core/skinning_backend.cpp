#include "core/skinning_backend.h"

#include "core/assert.h"

namespace core {

const char* toString(SkinningMethod method) {
    switch (method) {
        case SkinningMethod::Rigid: return "rigid";
        case SkinningMethod::LinearBlend: return "linear-blend";
        case SkinningMethod::DualQuaternion: return "dual-quaternion";
    }
    return "unknown";
}

const char* toString(SkinningDevice device) {
    return device == SkinningDevice::Cpu ? "cpu" : "gpu";
}

void BackendRegistry::add(BackendInfo info, Factory factory) {
    SKIN_ASSERT(!info.name.empty() && factory, "core::BackendRegistry::add(): empty backend");
    SKIN_ASSERT(find(info.name) == nullptr, "core::BackendRegistry::add(): duplicate name");
    m_entries.push_back({std::move(info), std::move(factory)});
}

std::vector<BackendInfo> BackendRegistry::list() const {
    std::vector<BackendInfo> out;
    out.reserve(m_entries.size());
    for (const Entry& e : m_entries) out.push_back(e.info);
    return out;
}

const BackendInfo* BackendRegistry::find(std::string_view name) const {
    for (const Entry& e : m_entries)
        if (e.info.name == name) return &e.info;
    return nullptr;
}

std::unique_ptr<SkinningBackend> BackendRegistry::create(std::string_view name) const {
    for (const Entry& e : m_entries)
        if (e.info.name == name) return e.factory();
    return nullptr;
}

}  // namespace core
