# libFuzzer targets for the seed file readers and core::buildClip (docs/core.md, Fuzzing).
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

set(SKIN_FUZZ_TARGETS fuzz_basemesh fuzz_skeleton fuzz_animation fuzz_build_clip)
foreach(target ${SKIN_FUZZ_TARGETS})
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE skinspect_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
endforeach()
# `cmake --build build-fuzz --target fuzz_all` builds only the core and these.
add_custom_target(fuzz_all DEPENDS ${SKIN_FUZZ_TARGETS})
