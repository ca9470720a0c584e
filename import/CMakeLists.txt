# skinspect_import: Assimp scenes -> core types. Links core and Assimp; no Qt, no GL.
# nlohmann-json reads glTF animation samplers Assimp 5.2.5 gets wrong (header-only, private).
find_package(nlohmann_json 3.2 REQUIRED)
add_library(skinspect_import STATIC
    import_scene.cpp
    import_report.cpp
    apply_animation.cpp
    scene_archive.cpp
    isolated_import.cpp
    internal/worker_protocol.cpp
    export_gltf.cpp
    internal/texture_source.cpp
    internal/axis_conversion.cpp
    internal/scene_graph.cpp
    internal/skin_builder.cpp
    internal/clip_builder.cpp
    internal/clip_analysis.cpp
    internal/gltf_container.cpp
    internal/gltf_preflight.cpp
    internal/gltf_animation.cpp
    internal/gltf_skin_check.cpp)
set_target_properties(skinspect_import PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                                                  POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinspect_import PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinspect_import PUBLIC skinspect_core PRIVATE assimp::assimp nlohmann_json::nlohmann_json)
