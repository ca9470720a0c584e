# Command lines are parsed by CLI11 (header-only; command_line.cpp), --json is written with
# nlohmann-json (json.h).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
add_library(skinspect_cli_commands STATIC
    cli/options.cpp cli/command_line.cpp cli/suggest.cpp cli/text_layout.cpp cli/commands.cpp
    cli/json.cpp cli/loaded_files.cpp
    cli/cmd_info.cpp cli/cmd_check.cpp cli/cmd_skin.cpp cli/cmd_convert.cpp cli/scene_loading.cpp
    cli/cmd_bench.cpp cli/bench_output.cpp
    cli/cmd_compare.cpp cli/backend_set.cpp cli/info_joint.cpp cli/clip_analysis.cpp)
target_link_libraries(skinspect_cli_commands PUBLIC skinspect_core nlohmann_json::nlohmann_json
                                             PRIVATE CLI11::CLI11)
set_target_properties(skinspect_cli_commands PROPERTIES AUTOMOC OFF)
# `bench` falls back to the source tree's data_skinning/ when none is beside the executable.
target_compile_definitions(skinspect_cli_commands PRIVATE SKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# With import/ (Assimp found): info, check, skin and render read glTF, FBX, Collada, ...,
# each file in a skinspect-import-worker process beside the executable (isolated_import.h).
if(TARGET skinspect_import)
  add_executable(skinspect-import-worker import_worker_main.cpp)
  target_link_libraries(skinspect-import-worker PRIVATE skinspect_import)
  set_target_properties(skinspect-import-worker PROPERTIES AUTOMOC OFF)
  target_link_libraries(skinspect_cli_commands PUBLIC skinspect_import)
  target_compile_definitions(skinspect_cli_commands PUBLIC SKIN_HAVE_IMPORT=1)
else()
  target_compile_definitions(skinspect_cli_commands PUBLIC SKIN_HAVE_IMPORT=0)
endif()
# With render/ (not SKIN_CORE_ONLY): `render`, and the GPU backends in `skin`/`backends`.
if(TARGET skinspect_render)
  target_sources(skinspect_cli_commands PRIVATE cli/cmd_render.cpp cli/gl_session.cpp)
  target_link_libraries(skinspect_cli_commands PUBLIC skinspect_render)
  target_compile_definitions(skinspect_cli_commands PUBLIC SKIN_HAVE_RENDER=1)
else()
  target_compile_definitions(skinspect_cli_commands PUBLIC SKIN_HAVE_RENDER=0)
endif()

add_executable(skinspect-cli cli_main.cpp)
target_link_libraries(skinspect-cli PRIVATE skinspect_cli_commands)
# `skinspect-cli --version`: the project's version, from project() above.
target_compile_definitions(skinspect-cli PRIVATE SKIN_VERSION="${PROJECT_VERSION}")
set_target_properties(skinspect-cli PROPERTIES AUTOMOC OFF)
if(TARGET skinspect-import-worker)
  add_dependencies(skinspect-cli skinspect-import-worker)
endif()

# The inspector application (ui/). Not built with SKIN_CORE_ONLY.
if(TARGET skinspect_ui)
  add_executable(skinspect main.cpp)
  target_link_libraries(skinspect PRIVATE skinspect_ui)
  if(TARGET skinspect-import-worker)
    add_dependencies(skinspect skinspect-import-worker)
  endif()
  target_compile_definitions(skinspect PRIVATE SKIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SKIN_VERSION="${PROJECT_VERSION}")
endif()
