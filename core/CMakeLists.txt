# skinspect_core: std + GLM, plus Highway (SIMD with run-time dispatch) and std::thread
# for the fast CPU skinning kernels. No Qt, no OpenGL (checked by .ci/check-layering).
find_package(hwy REQUIRED)
find_package(Threads REQUIRED)

# The SIMD kernels pick their instruction set at run time (Highway compiles AVX-512, AVX2,
# SSE4, SSSE3 and a scalar fallback), so the binary stays portable x86-64. -march=native
# would make the build depend on the compiling machine: off unless asked for.
option(SKIN_MARCH_NATIVE "Compile the core with -march=native (not portable)" OFF)

file(GLOB SKIN_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/simd/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/skinning/*.cpp)
add_library(skinspect_core STATIC ${SKIN_CORE_SOURCES})
set_target_properties(skinspect_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                                                POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinspect_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinspect_core PUBLIC glm::glm PRIVATE hwy::hwy Threads::Threads)
if(SKIN_MARCH_NATIVE)
  target_compile_options(skinspect_core PRIVATE -march=native)
endif()

# The baseline GLM loop (cpu-lbs-glm-scalar) is compiled -O3, once per Highway target, so
# that the speed-ups are measured against the best a compiler makes of the plain loop
# (skinning/palette_glm_loop.h). -O3 comes after the build type's -O2 on the command line.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/skinning/palette_glm_loop.cpp
                            PROPERTIES COMPILE_OPTIONS -O3)
# The SIMD kernels get the same -O3 as the baseline they are compared with.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/simd/skinning_kernels.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/simd/grouped_kernels.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/simd/dqs_kernels.cpp
                            PROPERTIES COMPILE_OPTIONS -O3)
