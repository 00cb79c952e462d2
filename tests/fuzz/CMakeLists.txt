# libFuzzer harnesses (FREECUT_FUZZ=ON, clang only; tools/freecut fuzz builds
# them in build-fuzz/ and runs each on its seed corpus, corpus/<harness>/).
# The whole project is compiled with -fsanitize=fuzzer-no-link plus ASan and
# UBSan (top-level CMakeLists.txt); each harness links libFuzzer's main.

function(freecut_add_fuzzer name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE freecut_io freecut_gltf freecut_cut freecut_warnings)
  add_dependencies(freecut_fuzzers ${name})
endfunction()

add_custom_target(freecut_fuzzers)

foreach(format obj ply off stl gltf)
  freecut_add_fuzzer(fuzz_${format} fuzz_mesh_loaders.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE FREECUT_FUZZ_FORMAT="${format}")
endforeach()

freecut_add_fuzzer(fuzz_stroke fuzz_stroke_parser.cpp)

freecut_add_fuzzer(fuzz_cut fuzz_cut_stroke.cpp ${PROJECT_SOURCE_DIR}/tests/support/primitives.cpp)
target_include_directories(fuzz_cut PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
