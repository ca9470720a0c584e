add_executable(skinspect-cli cli_main.cpp)
target_link_libraries(skinspect-cli PRIVATE skinspect_core)
