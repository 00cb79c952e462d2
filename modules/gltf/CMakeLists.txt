# freecut_gltf: glTF 2.0 load/save (tinygltf, compiled here with Draco enabled).
find_package(draco REQUIRED)
find_package(nlohmann_json REQUIRED)
# Debian keeps stb in /usr/include/stb (tinygltf includes <stb_image.h>); SYSTEM keeps its warnings out.
pkg_check_modules(STB REQUIRED stb)
file(GLOB FREECUT_GLTF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(freecut_gltf STATIC ${FREECUT_GLTF_SOURCES})
add_library(freecut::gltf ALIAS freecut_gltf)
target_include_directories(freecut_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(freecut_gltf PUBLIC freecut_cut PRIVATE draco::draco nlohmann_json::nlohmann_json freecut_warnings)
target_include_directories(freecut_gltf SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
