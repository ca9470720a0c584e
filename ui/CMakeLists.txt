# skinspect_ui: the inspector's widgets (Session, models, docks, viewport, main window).
# Links core, render (when present), Qt Widgets and OpenGLWidgets; never app/.
file(GLOB SKIN_UI_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/docks/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
file(GLOB SKIN_UI_HEADERS CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/docks/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/models/*.h
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.h)
add_library(skinspect_ui STATIC ${SKIN_UI_SOURCES} ${SKIN_UI_HEADERS})
set_target_properties(skinspect_ui PROPERTIES AUTOMOC ON)
target_include_directories(skinspect_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinspect_ui PUBLIC skinspect_core Qt6::Widgets Qt6::OpenGLWidgets
                                          Qt6::Concurrent Qt6::Charts)
if(TARGET skinspect_render)
  target_link_libraries(skinspect_ui PUBLIC skinspect_render)
endif()
# Files Assimp reads (glTF, FBX, .x, BVH, ...) open through skinspect_import when it is built.
if(TARGET skinspect_import)
  target_link_libraries(skinspect_ui PUBLIC skinspect_import)
  target_compile_definitions(skinspect_ui PUBLIC SKIN_HAVE_IMPORT=1)
endif()
