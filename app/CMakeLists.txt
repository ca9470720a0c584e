add_library(skinspect_cli_commands STATIC
    cli/options.cpp cli/json.cpp cli/loaded_files.cpp
    cli/cmd_info.cpp cli/cmd_check.cpp cli/cmd_skin.cpp cli/cmd_convert.cpp)
target_link_libraries(skinspect_cli_commands PUBLIC skinspect_core)
set_target_properties(skinspect_cli_commands PROPERTIES AUTOMOC OFF)

add_executable(skinspect-cli cli_main.cpp)
target_link_libraries(skinspect-cli PRIVATE skinspect_cli_commands)
set_target_properties(skinspect-cli PROPERTIES AUTOMOC OFF)
