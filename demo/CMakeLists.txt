# freecut_demo: the game (engine + renderer + Dear ImGui overlay). Its code
# is the library freecut_demo_lib, so that tests can reach it; the
# executable is main.cpp alone. `tools/freecut demo` runs it.
if(NOT TARGET freecut_render)
  message(STATUS "freecut_demo needs freecut_render (FREECUT_BUILD_ENGINE and FREECUT_BUILD_RENDER): not built")
  return()
endif()

# Debian's libimgui: libimgui.a holds the core and the GLFW and OpenGL 3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(DEMO_GLFW3 REQUIRED IMPORTED_TARGET glfw3)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(DEMO_STB REQUIRED IMPORTED_TARGET stb)  # stb_image decodes the assets' textures

file(GLOB FREECUT_DEMO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM FREECUT_DEMO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(freecut_demo_lib STATIC ${FREECUT_DEMO_SOURCES})
target_include_directories(freecut_demo_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(freecut_demo_lib SYSTEM PRIVATE /usr/include/imgui/backends)
target_link_libraries(freecut_demo_lib PUBLIC freecut_render freecut_engine freecut_gltf freecut_cut
  PRIVATE PkgConfig::IMGUI PkgConfig::DEMO_GLFW3 PkgConfig::DEMO_STB nlohmann_json::nlohmann_json freecut_warnings)
target_compile_definitions(freecut_demo_lib PRIVATE FREECUT_DEMO_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

add_executable(freecut_demo ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(freecut_demo PRIVATE freecut_demo_lib freecut_warnings)
