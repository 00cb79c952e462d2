# freecut_render: the window (GLFW, OpenGL 3.3 core), the renderer, debug draw
# and the render system. Included from engine/CMakeLists.txt; built when
# FREECUT_BUILD_RENDER is on; everything else in engine/ builds without it.
#
# GL entry points: no loader is vendored. Mesa's libGL (glvnd) exports every
# core entry point, so the sources declare them with GL_GLEXT_PROTOTYPES and
# <GL/glcorearb.h> (src/render/gl_api.h) and link OpenGL::GL directly.
if(NOT FREECUT_BUILD_RENDER)
  return()
endif()

set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)

file(GLOB FREECUT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp)
add_library(freecut_render STATIC ${FREECUT_RENDER_SOURCES})
add_library(freecut::render ALIAS freecut_render)
target_include_directories(freecut_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(freecut_render PUBLIC freecut_engine PRIVATE freecut_gltf OpenGL::GL PkgConfig::GLFW3
  freecut_warnings)
