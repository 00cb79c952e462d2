# Command-line tools. Each is one executable; tools/freecut (the script) runs them.

# meshinfo MESH [--json]: what the validators say of a mesh file.
find_package(nlohmann_json REQUIRED)
add_executable(meshinfo meshinfo.cpp)
target_link_libraries(meshinfo PRIVATE freecut_io freecut_cut nlohmann_json::nlohmann_json freecut_warnings)
