#pragma once
// glTF 2.0 files that Assimp 5.2.5 crashes on, recognised in the JSON before Assimp reads
// the file. The app imports in a worker process that survives such a crash
// (isolated_import.h), but the CLI and the in-process fallback do not, and an error naming
// the cause says more than "the importer crashed". Found by fuzz/fuzz_import_gltf. Internal.

#include <filesystem>
#include <string>

namespace import::internal {

// Why `path` (.gltf or .glb) must not be handed to Assimp, or "" when nothing known was
// found. A file whose container or JSON cannot be read is refused ("not a glTF 2.0 file (the
// JSON cannot be parsed); not imported"): Assimp would give it to its other importers by
// content, and OpenGEX's parser reads past the end of some such text. Known, for a node that
// shows a mesh with a skin:
//  - the skin has no inverseBindMatrices member (optional in glTF 2.0, 3.7.3: identity
//    matrices); Assimp dereferences the absent accessor (assimp#3465). "node 0 'body':
//    skin 0 has no inverseBindMatrices, which Assimp 5.2.5 crashes on (assimp#3465); not
//    imported";
//  - a primitive of the mesh has more WEIGHTS_n sets than JOINTS_n (and at least one);
//    Assimp reads a JOINTS_n past the ones there are. "mesh 0 'arm', primitive 0 has 2
//    WEIGHTS_n sets and 1 JOINTS_n, which Assimp 5.2.5 crashes on in a skinned mesh; not
//    imported".
std::string gltfAssimpCrash(const std::filesystem::path& path);

}  // namespace import::internal
