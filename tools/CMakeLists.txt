# Command-line tools. Each is one executable; tools/freecut (the script) runs them.

# meshinfo MESH [--json]: what the validators say of a mesh file.
find_package(nlohmann_json REQUIRED)
add_executable(meshinfo meshinfo.cpp)
target_link_libraries(meshinfo PRIVATE freecut_io freecut_cut nlohmann_json::nlohmann_json freecut_warnings)

# meshslice INPUT --stroke STROKE.json ...: the headless cutting CLI.
add_executable(meshslice meshslice.cpp)
target_link_libraries(meshslice PRIVATE freecut_io freecut_gltf freecut_cut nlohmann_json::nlohmann_json freecut_warnings)

# mkassets [OUTDIR]: writes the project's procedural game assets (assets/*.glb), deterministically.
file(GLOB FREECUT_ASSETGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assetgen/*.cpp)
add_executable(mkassets mkassets.cpp ${FREECUT_ASSETGEN_SOURCES})
target_include_directories(mkassets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mkassets PRIVATE freecut_gltf freecut_cut freecut_warnings)
target_compile_definitions(mkassets PRIVATE FREECUT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# slicebench: Tables 2 and 3 and the Newton comparison (tools/freecut bench).
# memory_meter.cpp replaces the global operator new to count peak heap bytes; the
# sweep's spheres come from the asset generator (the one that made sphere-hi.glb).
add_executable(slicebench slicebench.cpp memory_meter.cpp assetgen/lathe.cpp assetgen/mesh_builder.cpp)
target_include_directories(slicebench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slicebench PRIVATE freecut_io freecut_cut nlohmann_json::nlohmann_json freecut_warnings)
target_compile_definitions(slicebench PRIVATE FREECUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# enginebench: the engine's slice system step per cut (cut + spawn + colliders + bodies) on the assets.
if(TARGET freecut_engine)
  add_executable(enginebench enginebench.cpp)
  target_link_libraries(enginebench PRIVATE freecut_engine freecut_warnings)
  target_compile_definitions(enginebench PRIVATE FREECUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# soak: the long property run (>= 1,000,000 seeded random cuts, invariants and
# memory growth checked); shares the test support's stroke generator and checks.
set(FREECUT_TEST_SUPPORT ${PROJECT_SOURCE_DIR}/tests/support)
add_executable(soak soak.cpp ${FREECUT_TEST_SUPPORT}/random_strokes.cpp ${FREECUT_TEST_SUPPORT}/cut_invariants.cpp
  ${FREECUT_TEST_SUPPORT}/primitives.cpp)
target_include_directories(soak PRIVATE ${FREECUT_TEST_SUPPORT})
target_link_libraries(soak PRIVATE freecut_io freecut_cut freecut_warnings)
target_compile_definitions(soak PRIVATE FREECUT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FREECUT_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes")
