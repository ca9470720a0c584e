# libFuzzer targets for the seed file readers, core::buildClip and the glTF import
# (docs/core.md, Fuzzing).
# Added by the root CMakeLists.txt when SKIN_FUZZ is ON, which has checked for clang and
# instruments the whole build (-fsanitize=fuzzer-no-link, address, undefined).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles(
  "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
  SKIN_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT SKIN_HAVE_LIBFUZZER)
  message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer: libFuzzer's runtime is missing "
          "(Debian: apt-get install libclang-rt-14-dev)")
endif()

# One target per source file of that name, linking `library` and libFuzzer's main().
function(skin_fuzz_target target library)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
endfunction()

set(SKIN_FUZZ_TARGETS fuzz_basemesh fuzz_skeleton fuzz_animation fuzz_build_clip)
foreach(target ${SKIN_FUZZ_TARGETS})
  skin_fuzz_target(${target} skinspect_core)
endforeach()
# glTF through importScene(): only where the import library is built (Assimp found).
if(TARGET skinspect_import)
  skin_fuzz_target(fuzz_import_gltf skinspect_import)
  list(APPEND SKIN_FUZZ_TARGETS fuzz_import_gltf)
endif()
# `cmake --build build-fuzz --target fuzz_all` builds only the core, the import library
# (when present) and these.
add_custom_target(fuzz_all DEPENDS ${SKIN_FUZZ_TARGETS})
