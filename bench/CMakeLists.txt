# Benchmarks: speed goals live here, never in unit tests. Built by default, not run by CTest.

# Text reader speed (.basemesh, .animation): prints MB/s; goal >= 150 MB/s for .basemesh.
add_executable(skinspect-parse-bench parse_bench.cpp)
target_link_libraries(skinspect-parse-bench PRIVATE skinspect_core)

# CPU skinning kernels (Google Benchmark) on two data sets (the shipped character, and the
# same with 4 influences per vertex) at 10k, 100k, 1M and 4M vertices: baseline GLM loop,
# palette SIMD (1 and 2 threads, positions / normals / unit normals), 4-slot palette, seed
# scalar / SIMD / 4-slot, dual quaternions; prints a summary with ratios to the baseline, to
# the memory-bandwidth bound and to 1 thread, and the speed targets met or not.
find_package(benchmark REQUIRED)
add_executable(skinspect-kernel-bench kernel_bench.cpp kernel_cases.cpp kernel_summary.cpp
                                      native_glm_loop.cpp)
# The baseline loop's -march=native copy (native_glm_loop.h): bench-only, never in core.
set_source_files_properties(native_glm_loop.cpp PROPERTIES COMPILE_OPTIONS "-O3;-march=native")
target_link_libraries(skinspect-kernel-bench PRIVATE skinspect_core benchmark::benchmark)
target_compile_definitions(skinspect-kernel-bench PRIVATE
                           SKIN_DATA_DIR="${PROJECT_SOURCE_DIR}/data_skinning")
