# Benchmarks: speed goals live here, never in unit tests. Built by default, not run by CTest.

# Text reader speed (.basemesh, .animation): prints MB/s; goal >= 150 MB/s for .basemesh.
add_executable(skinspect-parse-bench parse_bench.cpp)
target_link_libraries(skinspect-parse-bench PRIVATE skinspect_core)
