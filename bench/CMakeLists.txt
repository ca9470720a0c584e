# Benchmarks: speed goals live here, never in unit tests. Built by default, not run by CTest.

# Text reader speed (.basemesh, .animation): prints MB/s; goal >= 150 MB/s for .basemesh.
add_executable(skinspect-parse-bench parse_bench.cpp)
target_link_libraries(skinspect-parse-bench PRIVATE skinspect_core)

# CPU skinning kernels (Google Benchmark): baseline GLM loop, palette SIMD (1 and 2 threads,
# positions / normals), seed scalar / SIMD at 10k, 100k and 1M vertices; prints a summary
# with ratios to the baseline and to the memory-bandwidth bound.
find_package(benchmark REQUIRED)
add_executable(skinspect-kernel-bench kernel_bench.cpp)
target_link_libraries(skinspect-kernel-bench PRIVATE skinspect_core benchmark::benchmark)
target_compile_definitions(skinspect-kernel-bench PRIVATE
                           SKIN_DATA_DIR="${PROJECT_SOURCE_DIR}/data_skinning")
