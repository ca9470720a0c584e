#pragma once
// Backends of the registry (backendRegistry()) created and prepared for one character, for
// the commands that skin with several or with one named on the command line (compare,
// check --backend). A GPU backend gets the process's offscreen OpenGL context first
// (gl_session.h), made once and kept current: its skin() then reads back what the GPU
// computed. The set owns both and releases the backends before the context.

#include <memory>
#include <string>
#include <vector>

#include "core/character.h"
#include "core/skinning_backend.h"

namespace render {
class OffscreenContext;
}

namespace cli {

// The registry entry named `name`; nullptr with "unknown backend 'X' (available: ...)" in
// `error`.
const core::BackendInfo* findBackend(const std::string& name, std::string& error);

class BackendSet {
public:
    BackendSet();
    ~BackendSet();
    BackendSet(const BackendSet&) = delete;
    BackendSet& operator=(const BackendSet&) = delete;

    // Creates `info`'s backend and prepares it for `character` (which need not outlive the
    // set). nullptr with `error` set when no OpenGL context can be made or the backend
    // refuses the character (its report's text).
    core::SkinningBackend* add(const core::BackendInfo& info, const core::Character& character,
                               std::string& error);

private:
    std::unique_ptr<render::OffscreenContext> m_context;  // declared first: destroyed last
    std::vector<std::unique_ptr<core::SkinningBackend>> m_backends;
};

}  // namespace cli
