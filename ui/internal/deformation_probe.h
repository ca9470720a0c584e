#pragma once
// Deforms a character with any backend of the registry on the calling (GUI) thread and
// hands back what that backend computed: for a CPU backend its skin() output, for a GPU
// backend what its skinning pass wrote on the GPU, read back (transform feedback or the
// compute buffer), never a CPU re-computation. What the Compare panel and the vertex
// derivation compare.
//
// GPU backends run in an offscreen OpenGL context of the probe's own (created on first
// use; the viewport's context is never touched): deform() makes it current, skins, and
// restores whatever context was current before (the call may come from inside a paint).
// Backends are prepared once per character and kept per name; setCharacter() drops them.

#include <QString>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/character.h"
#include "core/pose.h"
#include "core/skinning_backend.h"

namespace render {
class OffscreenContext;
}

namespace ui::internal {

class DeformationProbe {
public:
    // `registry` must outlive the probe (the Session's, render::allBackends()).
    explicit DeformationProbe(const core::BackendRegistry& registry);
    ~DeformationProbe();  // releases GPU backends with their context current
    DeformationProbe(const DeformationProbe&) = delete;
    DeformationProbe& operator=(const DeformationProbe&) = delete;

    // The character every later deform() uses (nullptr: none). Drops the prepared backends
    // when it changes.
    void setCharacter(std::shared_ptr<const core::Character> character);

    // Deforms the character in `pose` with backend `name` into `positions` (resized to the
    // vertex count) and, when non-null, `normals` (likewise). False with *error when there
    // is no character, the name is unknown, the backend cannot deform this character (its
    // message), a GPU backend finds no OpenGL context, or skin() fails (the outputs then
    // hold no result). Allocates nothing once the outputs have the vertex count and the
    // backend is prepared.
    bool deform(const std::string& name, const core::Pose& pose, std::vector<glm::vec3>& positions,
                std::vector<glm::vec3>* normals, QString* error);

    // True when `name` is a registered GPU backend.
    bool isGpu(const std::string& name) const;

private:
    core::SkinningBackend* backendFor(const std::string& name, QString* error);
    bool ensureContext(QString* error);
    void releaseBackends();

    const core::BackendRegistry& m_registry;
    std::shared_ptr<const core::Character> m_character;
    std::map<std::string, std::unique_ptr<core::SkinningBackend>> m_backends;  // prepared
    std::map<std::string, QString> m_refusals;  // backends that refused this character
    std::unique_ptr<render::OffscreenContext> m_gl;
};

}  // namespace ui::internal
