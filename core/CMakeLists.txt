# skinspect_core: std + GLM only. No Qt, no OpenGL (checked by .ci/check-layering).
file(GLOB SKIN_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(skinspect_core STATIC ${SKIN_CORE_SOURCES})
set_target_properties(skinspect_core PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF
                                                POSITION_INDEPENDENT_CODE ON)
target_include_directories(skinspect_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinspect_core PUBLIC glm::glm)
