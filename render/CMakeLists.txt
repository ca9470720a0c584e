# skinspect_render: core + Qt Gui/OpenGL, no Widgets (checked by .ci/check-layering).
# OpenGL 3.3 core (4.3 for the compute backend, where available); the shaders in shaders/
# are compiled into the library as resources.
file(GLOB SKIN_RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(skinspect_render STATIC ${SKIN_RENDER_SOURCES})
set_target_properties(skinspect_render PROPERTIES AUTOMOC OFF AUTOUIC OFF)
target_include_directories(skinspect_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinspect_render PUBLIC skinspect_core Qt6::Gui Qt6::OpenGL)

set(SKIN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
file(GLOB SKIN_SHADERS CONFIGURE_DEPENDS RELATIVE ${SKIN_SHADER_DIR}
     ${SKIN_SHADER_DIR}/*.vert ${SKIN_SHADER_DIR}/*.frag ${SKIN_SHADER_DIR}/*.geom
     ${SKIN_SHADER_DIR}/*.comp ${SKIN_SHADER_DIR}/*.glsl)
list(TRANSFORM SKIN_SHADERS PREPEND ${SKIN_SHADER_DIR}/)
# ":/shaders/skinner.vert" etc. (BASE strips the source directory).
qt_add_resources(skinspect_render "skinspect_shaders" PREFIX "/shaders" BASE ${SKIN_SHADER_DIR}
                 FILES ${SKIN_SHADERS})
