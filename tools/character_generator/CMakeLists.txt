# skinspect-generate-character OUTDIR: writes the shipped character (data_skinning/).
find_package(Qt6 6.4 REQUIRED COMPONENTS Gui)
find_package(meshoptimizer REQUIRED)

add_executable(skinspect-generate-character
    main.cpp
    skeleton_def.cpp
    implicit_body.cpp
    polygonise.cpp
    mesh_cleanup.cpp
    edge_collapse.cpp
    weights.cpp
    animation_rig.cpp
    animation_clips.cpp
    texture.cpp
    preview_export.cpp)
set_target_properties(skinspect-generate-character PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
target_link_libraries(skinspect-generate-character PRIVATE skinspect_core Qt6::Gui
                      meshoptimizer::meshoptimizer)
# The test suite regenerates the character (tests/character/tst_generator_output): keep the
# generator fast in Debug builds too. The output is identical at every optimisation level.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(skinspect-generate-character PRIVATE -O2)
endif()
