#include "core/skinning_backend.h"

#include "core/assert.h"
#include "core/skinning/dqs.h"
#include "core/skinning/lbs_palette.h"
#include "core/skinning/seed_form.h"

namespace core {

const char* toString(SkinningDevice device) {
    return device == SkinningDevice::Cpu ? "cpu" : "gpu";
}

const char* toString(NormalLength length) {
    return length == NormalLength::Unit ? "unit" : "unnormalised";
}

void BackendRegistry::add(BackendInfo info, Factory factory) {
    SKIN_ASSERT(!info.name.empty() && factory, "core::BackendRegistry::add(): empty backend");
    SKIN_ASSERT(info.module, "core::BackendRegistry::add(): backend without a method module");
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

void registerCpuBackends(BackendRegistry& registry) {
    registry.add(kRigidBackendInfo, makeCpuRigidBackend);
    registry.add(kSeedBackendInfo, [] { return makeCpuLbsSeedBackend(); });
    registry.add(kSeedScalarBackendInfo, makeCpuLbsSeedScalarBackend);
    registry.add(kPaletteBackendInfo, [] { return makeCpuLbsPaletteBackend(); });
    registry.add(kGlmScalarBackendInfo, makeCpuLbsGlmScalarBackend);
    registry.add(kDqsBackendInfo, makeCpuDqsBackend);
}

}  // namespace core
