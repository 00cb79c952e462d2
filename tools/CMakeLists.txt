# Command-line tools. Each is one executable; tools/freecut (the script) runs them.

# meshinfo MESH [--json]: what the validators say of a mesh file.
find_package(nlohmann_json REQUIRED)
add_executable(meshinfo meshinfo.cpp)
target_link_libraries(meshinfo PRIVATE freecut_io freecut_cut nlohmann_json::nlohmann_json freecut_warnings)

# meshslice INPUT --stroke STROKE.json ...: the headless cutting CLI.
add_executable(meshslice meshslice.cpp)
target_link_libraries(meshslice PRIVATE freecut_io freecut_gltf freecut_cut nlohmann_json::nlohmann_json freecut_warnings)
