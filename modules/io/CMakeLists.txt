# freecut_io: mesh files (OBJ, PLY, OFF, STL; glTF through freecut_gltf) and stroke files (JSON).
find_package(nlohmann_json REQUIRED)
file(GLOB FREECUT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(freecut_io STATIC ${FREECUT_IO_SOURCES})
add_library(freecut::io ALIAS freecut_io)
target_include_directories(freecut_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(freecut_io PUBLIC freecut_cut freecut_gltf PRIVATE nlohmann_json::nlohmann_json freecut_warnings)
