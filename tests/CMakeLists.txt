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
