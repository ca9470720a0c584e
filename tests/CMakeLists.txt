# One Qt Test executable per unit, mirroring the source tree:
# tests/core/tst_<unit>.cpp -> target tst_<unit>, CTest name core.<unit>.
configure_file(test_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/test_config.h @ONLY)

function(skin_add_test module source)
    get_filename_component(target ${source} NAME_WE)
    string(REGEX REPLACE "^tst_" "" unit ${target})
    add_executable(${target} ${source})
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(${target} PRIVATE Qt6::Test ${ARGN})
    add_test(NAME ${module}.${unit} COMMAND ${target})
    set_tests_properties(${module}.${unit} PROPERTIES LABELS ${module})
endfunction()

file(GLOB SKIN_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/tst_*.cpp)
foreach(test ${SKIN_CORE_TESTS})
    skin_add_test(core ${test} skinspect_core)
endforeach()

# skinspect-cli end to end (runs the real executable on the fixtures).
skin_add_test(app ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_cli.cpp Qt6::Core)
target_compile_definitions(tst_cli PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
add_dependencies(tst_cli skinspect-cli)
if(TARGET skinspect_import)
    target_compile_definitions(tst_cli PRIVATE SKIN_HAVE_IMPORT=1
                               SKIN_ASSIMP_MODELS_DIR="/usr/share/assimp/models")
endif()

# skinspect-cli with clips: --interp, --blend, convert --rate, seed-backend refusals,
# --allow-partial, unique clip names.
skin_add_test(app ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_cli_clips.cpp Qt6::Core)
target_compile_definitions(tst_cli_clips PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
add_dependencies(tst_cli_clips skinspect-cli)
if(TARGET skinspect_import)
    target_compile_definitions(tst_cli_clips PRIVATE SKIN_HAVE_IMPORT=1
                               SKIN_ASSIMP_MODELS_DIR="/usr/share/assimp/models")
endif()
if(TARGET skinspect_render)
    target_compile_definitions(tst_cli_clips PRIVATE SKIN_HAVE_RENDER=1)
endif()

# skinspect-cli compare, info --joint and check --anim on CPU backends, against the methods'
# double references (links the core for them); the GPU side is render/tst_cli_compare_gl.
skin_add_test(app ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_cli_compare.cpp Qt6::Core skinspect_core)
target_compile_definitions(tst_cli_compare PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
add_dependencies(tst_cli_compare skinspect-cli)
if(TARGET skinspect_import)
    target_compile_definitions(tst_cli_compare PRIVATE SKIN_HAVE_IMPORT=1)
endif()

# skinspect-cli --help / -h of every command, --version, "did you mean", the formats in the
# top-level help, aligned tables.
skin_add_test(app ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_cli_help.cpp Qt6::Core)
target_compile_definitions(tst_cli_help PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>"
                           SKIN_EXPECTED_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_cli_help skinspect-cli)
if(TARGET skinspect_import)
    target_compile_definitions(tst_cli_help PRIVATE SKIN_HAVE_IMPORT=1)
endif()
if(TARGET skinspect_render)
    target_compile_definitions(tst_cli_help PRIVATE SKIN_HAVE_RENDER=1)
endif()

# skinspect-cli bench end to end; with render/ it also runs a GPU backend (label gl).
skin_add_test(app ${CMAKE_CURRENT_SOURCE_DIR}/app/tst_cli_bench.cpp Qt6::Core)
target_compile_definitions(tst_cli_bench PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
add_dependencies(tst_cli_bench skinspect-cli)
if(TARGET skinspect_render)
    target_compile_definitions(tst_cli_bench PRIVATE SKIN_HAVE_RENDER=1)
    set_tests_properties(app.cli_bench PROPERTIES LABELS "app;gl")
endif()

# render/: the camera is pure math (label render); the OpenGL tests carry the label gl and
# run in CI under xvfb-run (Mesa llvmpipe), where they must not skip.
if(TARGET skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_camera.cpp skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_framing.cpp skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_render_options.cpp skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_color_ramps.cpp skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_joint_dot_sizes.cpp skinspect_render)
    # The orientation aids' geometry without GL: grid spacing, bone octahedra, axis gizmo.
    foreach(unit grid_spacing skeleton_shapes axis_gizmo)
        skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_${unit}.cpp skinspect_render)
    endforeach()
    foreach(unit gpu_skinning render_image render_scalar shader_program gl33_fallback
                 render_overlays)
        skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_${unit}.cpp skinspect_render)
        set_tests_properties(render.${unit} PROPERTIES LABELS "render;gl")
    endforeach()
    # skinspect-cli render / skin --backend gpu-lbs-seed, end to end.
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_cli_render.cpp Qt6::Gui)
    target_compile_definitions(tst_cli_render PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
    add_dependencies(tst_cli_render skinspect-cli)
    set_tests_properties(render.cli_render PROPERTIES LABELS "render;gl")
    # skinspect-cli compare / check --backend with GPU backends (read back) against the CPU.
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_cli_compare_gl.cpp Qt6::Core)
    target_compile_definitions(tst_cli_compare_gl PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
    add_dependencies(tst_cli_compare_gl skinspect-cli)
    set_tests_properties(render.cli_compare_gl PROPERTIES LABELS "render;gl")
endif()

# The conformance test: every registered backend against its method's reference, on the
# shipped clips and (with import/) on assimp-testmodels.
if(TARGET skinspect_render)
    skin_add_test(render ${CMAKE_CURRENT_SOURCE_DIR}/render/tst_backend_conformance.cpp skinspect_render)
    set_tests_properties(render.backend_conformance PROPERTIES LABELS "render;gl")
    if(TARGET skinspect_import)
        target_link_libraries(tst_backend_conformance PRIVATE skinspect_import)
        target_compile_definitions(tst_backend_conformance PRIVATE SKIN_HAVE_IMPORT=1
                                   SKIN_ASSIMP_MODELS_DIR="/usr/share/assimp/models")
    else()
        target_compile_definitions(tst_backend_conformance PRIVATE SKIN_HAVE_IMPORT=0)
    endif()
endif()

# ui: the Document, the Session and the models need no display (label ui); the main window tests drive
# the real window with QTest input events and need one (labels ui;gl, xvfb-run in CI).
if(TARGET skinspect_ui)
    foreach(unit document session session_playback joint_tree_model)
        skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_${unit}.cpp skinspect_ui)
    endforeach()
    file(GLOB SKIN_UI_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_main_window*.cpp)
    foreach(test ${SKIN_UI_GL_TESTS})
        get_filename_component(target ${test} NAME_WE)
        string(REGEX REPLACE "^tst_" "" unit ${target})
        skin_add_test(ui ${test} skinspect_ui)
        set_tests_properties(ui.${unit} PROPERTIES LABELS "ui;gl")
    endforeach()
    # The joint mapping dialog a load opens (a dialog: needs a display, label gl).
    skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_joint_mapping_dialog.cpp skinspect_ui)
    set_tests_properties(ui.joint_mapping_dialog PROPERTIES LABELS "ui;gl")
    # The orientation aids in the window: View menu, settings, joint names in the viewport.
    skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_view_overlays.cpp skinspect_ui)
    set_tests_properties(ui.view_overlays PROPERTIES LABELS "ui;gl")
    # The Benchmark dock runs real benchmarks, a GPU one among them, and the main window.
    skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_benchmark_dock.cpp skinspect_ui)
    set_tests_properties(ui.benchmark_dock PROPERTIES LABELS "ui;gl")
    # The Compare panel: its state (GPU backends through the probe) and the dock in the window.
    foreach(unit comparison compare_dock)
        skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_${unit}.cpp skinspect_ui)
        set_tests_properties(ui.${unit} PROPERTIES LABELS "ui;gl")
    endforeach()
    # The inspector views (Joint Inspector chain, Vertex dock with its GPU read-back, Curves
    # dock) in the real window, on the shipped character and imported models.
    foreach(unit joint_inspector vertex_dock curves_dock)
        skin_add_test(ui ${CMAKE_CURRENT_SOURCE_DIR}/ui/tst_${unit}.cpp skinspect_ui)
        set_tests_properties(ui.${unit} PROPERTIES LABELS "ui;gl")
        if(TARGET skinspect_import)
            target_compile_definitions(tst_${unit} PRIVATE SKIN_ASSIMP_MODELS_DIR="/usr/share/assimp/models")
            add_dependencies(tst_${unit} skinspect-import-worker)
        endif()
    endforeach()
    if(TARGET skinspect_import)  # SKIN_HAVE_IMPORT comes with skinspect_ui
        foreach(target tst_document tst_session tst_main_window tst_main_window_workbench tst_joint_mapping_dialog
                       tst_compare_dock)
            target_compile_definitions(${target} PRIVATE SKIN_HAVE_IMPORT=1
                                       SKIN_ASSIMP_MODELS_DIR="/usr/share/assimp/models"
                                       SKIN_IMPORT_WORKER="$<TARGET_FILE:skinspect-import-worker>")
            add_dependencies(${target} skinspect-import-worker)
        endforeach()
        # Imports run in the worker process, which is not beside the test executables.
        get_property(skin_ui_tests DIRECTORY PROPERTY TESTS)
        foreach(test ${skin_ui_tests})
            if(test MATCHES "^ui\\.")
                set_tests_properties(${test} PROPERTIES
                    ENVIRONMENT "SKINSPECT_IMPORT_WORKER=$<TARGET_FILE:skinspect-import-worker>")
            endif()
        endforeach()
    endif()
endif()

# character/: the shipped character in data_skinning/ (tools/character_generator). The
# regeneration test runs the generator (15-25 s) and compares every file byte for byte.
skin_add_test(character ${CMAKE_CURRENT_SOURCE_DIR}/character/tst_shipped_character.cpp skinspect_core)
if(TARGET skinspect-generate-character)
    skin_add_test(character ${CMAKE_CURRENT_SOURCE_DIR}/character/tst_generator_output.cpp Qt6::Core)
    target_compile_definitions(tst_generator_output PRIVATE
        SKIN_CHARACTER_GENERATOR="$<TARGET_FILE:skinspect-generate-character>")
    add_dependencies(tst_generator_output skinspect-generate-character)
    set_tests_properties(character.generator_output PROPERTIES TIMEOUT 300)
endif()

# import/: skinspect_import on Debian's assimp-testmodels (installed by .ci/run) and on
# malformed files written by the tests. The tests read Assimp directly for expectations.
if(TARGET skinspect_import)
    set(SKIN_ASSIMP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels directory")
    file(GLOB SKIN_IMPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/import/tst_*.cpp)
    foreach(test ${SKIN_IMPORT_TESTS})
        get_filename_component(target ${test} NAME_WE)
        skin_add_test(import ${test} skinspect_import assimp::assimp)
        target_compile_definitions(${target} PRIVATE SKIN_ASSIMP_MODELS_DIR="${SKIN_ASSIMP_MODELS_DIR}")
    endforeach()
    # The import in a child process runs the real worker executable.
    foreach(target tst_isolated_import tst_import_textures tst_axis_conversion tst_gltf_channels)
        target_compile_definitions(${target} PRIVATE SKIN_IMPORT_WORKER="$<TARGET_FILE:skinspect-import-worker>")
        add_dependencies(${target} skinspect-import-worker)
    endforeach()
    # skinspect-cli on imported files, end to end.
    target_compile_definitions(tst_cli_import PRIVATE SKIN_CLI_PATH="$<TARGET_FILE:skinspect-cli>")
    add_dependencies(tst_cli_import skinspect-cli)
endif()
