find_package(GTest REQUIRED)
include(GoogleTest)

# The support code every suite shares (fixtures, primitives, the cut
# invariants, random strokes), compiled once rather than once per suite.
add_library(freecut_test_support STATIC
  support/test_support.cpp support/primitives.cpp support/cut_checks.cpp
  support/cut_invariants.cpp support/random_strokes.cpp support/run_command.cpp)
target_include_directories(freecut_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(freecut_test_support PUBLIC GTest::gtest freecut_io freecut_cut PRIVATE freecut_warnings)
target_compile_definitions(freecut_test_support PUBLIC
  FREECUT_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/meshes"
  FREECUT_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  FREECUT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FREECUT_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test executable per source module; files are picked up by directory so
# that tests mirror the source tree. freecut_add_test_suite(NAME DIR [LABEL L] LIBRARIES...)
function(freecut_add_test_suite name dir)
  cmake_parse_arguments(PARSE_ARGV 2 suite "" "LABEL" "")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  # The support files (cut_invariants: stroke files) use freecut_io in every suite.
  target_link_libraries(${name} PRIVATE freecut_test_support GTest::gtest GTest::gtest_main freecut_warnings
    ${suite_UNPARSED_ARGUMENTS} freecut_io)
  set(properties TIMEOUT 600)
  if(suite_LABEL)
    list(APPEND properties LABELS ${suite_LABEL})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# CGAL's constrained Delaunay triangulation, the oracle of the CDT property tests (the core has its
# own). Its usage requirements (-frounding-math, GMP, MPFR) stay on this library. GLOBAL: static
# libraries pass CGAL's link dependencies on to the executables that link them.
find_package(CGAL REQUIRED GLOBAL)
add_library(freecut_cdt_oracle STATIC cut/oracle/cdt_cgal_oracle.cpp)
target_link_libraries(freecut_cdt_oracle PUBLIC glm::glm PRIVATE CGAL::CGAL freecut_warnings)
freecut_add_test_suite(freecut_cut_tests cut freecut_cut freecut_io freecut_cdt_oracle)
freecut_add_test_suite(freecut_io_tests io freecut_io freecut_cut)
freecut_add_test_suite(freecut_gltf_tests gltf freecut_gltf freecut_io freecut_cut)
freecut_add_test_suite(freecut_tools_tests tools freecut_io freecut_cut)
# A cut's peak heap bytes, counted by the benchmark's replacement operator new
# (tools/memory_meter.cpp): a suite of its own, so no other suite's allocator changes.
freecut_add_test_suite(freecut_memory_tests memory freecut_cut freecut_io)
target_sources(freecut_memory_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/memory_meter.cpp)
target_include_directories(freecut_memory_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_compile_definitions(freecut_memory_tests PRIVATE FREECUT_BENCH_DIR="${PROJECT_SOURCE_DIR}/tools/bench")
if(TARGET freecut_engine)
  freecut_add_test_suite(freecut_engine_tests engine freecut_engine freecut_gltf freecut_io freecut_cut)
endif()
# The renderer's tests open hidden GL windows: on a private Xvfb (started by
# support/xvfb_display.cpp with -displayfd) when DISPLAY is unset, Mesa llvmpipe.
if(TARGET freecut_render)
  # Label gl: the suites that load Mesa (see `tools/freecut sanitize`).
  freecut_add_test_suite(freecut_render_tests render LABEL gl freecut_render freecut_engine freecut_cut)
  target_sources(freecut_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/xvfb_display.cpp)
endif()
# The demo's scripted mode runs the built game under the same private Xvfb.
if(TARGET freecut_demo)
  freecut_add_test_suite(freecut_demo_tests demo LABEL gl freecut_demo_lib freecut_gltf freecut_cut)
  find_package(nlohmann_json REQUIRED)
  pkg_check_modules(TEST_STB REQUIRED IMPORTED_TARGET stb)
  target_sources(freecut_demo_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/xvfb_display.cpp)
  pkg_check_modules(TEST_GLFW3 REQUIRED IMPORTED_TARGET glfw3)  # key codes in the game tests
  target_link_libraries(freecut_demo_tests PRIVATE nlohmann_json::nlohmann_json PkgConfig::TEST_STB PkgConfig::TEST_GLFW3)
  target_compile_definitions(freecut_demo_tests PRIVATE FREECUT_DEMO_EXE="$<TARGET_FILE:freecut_demo>")
  add_dependencies(freecut_demo_tests freecut_demo)
endif()

# The meshinfo tests run the built tool and parse its JSON line.
if(TARGET meshinfo AND TARGET freecut_tools_tests)
  find_package(nlohmann_json REQUIRED)
  target_link_libraries(freecut_tools_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(freecut_tools_tests PRIVATE FREECUT_MESHINFO_EXE="$<TARGET_FILE:meshinfo>")
  add_dependencies(freecut_tools_tests meshinfo)
endif()

# The committed assets must be exactly what mkassets writes today.
if(TARGET mkassets AND TARGET freecut_tools_tests)
  target_compile_definitions(freecut_tools_tests PRIVATE FREECUT_MKASSETS_EXE="$<TARGET_FILE:mkassets>")
  add_dependencies(freecut_tools_tests mkassets)
endif()

# The meshslice tests run the CLI on real files and read its report and output back.
if(TARGET meshslice AND TARGET freecut_tools_tests)
  target_link_libraries(freecut_tools_tests PRIVATE freecut_gltf)
  target_compile_definitions(freecut_tools_tests PRIVATE FREECUT_MESHSLICE_EXE="$<TARGET_FILE:meshslice>")
  add_dependencies(freecut_tools_tests meshslice)
endif()

# One single-run pass of the benchmark: it must run to the end; it asserts no times.
if(TARGET slicebench)
  add_test(NAME SliceBench.SmokeSingleRun COMMAND slicebench --runs 1)
  set_tests_properties(SliceBench.SmokeSingleRun PROPERTIES TIMEOUT 300)
endif()
if(TARGET enginebench)
  add_test(NAME EngineBench.SmokeSingleRun COMMAND enginebench --runs 1)
  set_tests_properties(EngineBench.SmokeSingleRun PROPERTIES TIMEOUT 300)
endif()

# A tiny soak run (tools/soak, issue 9): the long runs are made by hand
# (tools/freecut soak); this one only keeps the executable working.
if(TARGET soak)
  add_test(NAME Soak.SmokeRun COMMAND soak --cuts 330 --failures ${CMAKE_CURRENT_BINARY_DIR}/soak-smoke-failures)
  set_tests_properties(Soak.SmokeRun PROPERTIES TIMEOUT 300)
endif()

# Exported files checked by third-party tools (issue 5): the Khronos glTF
# validator and glTF-Transform with the draco3d decoder, at the versions of the
# committed package-lock.json. npm ci runs once per lock change at build time,
# into the build folder (never the source tree); validate.mjs is copied beside
# node_modules so that node resolves the packages there.
if(TARGET freecut_gltf_tests)
  set(FREECUT_VALIDATOR_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validator)
  set(FREECUT_VALIDATOR_DIR ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator)
  set(FREECUT_VALIDATOR_STAMP ${FREECUT_VALIDATOR_DIR}/npm-ci.stamp)
  foreach(file package.json package-lock.json validate.mjs)
    configure_file(${FREECUT_VALIDATOR_SOURCE}/${file} ${FREECUT_VALIDATOR_DIR}/${file} COPYONLY)
  endforeach()
  find_program(FREECUT_NODE_EXE node)
  find_program(FREECUT_NPM_EXE npm)
  if(FREECUT_NODE_EXE AND FREECUT_NPM_EXE)
    add_custom_command(OUTPUT ${FREECUT_VALIDATOR_STAMP}
      COMMAND ${CMAKE_COMMAND} -DNPM=${FREECUT_NPM_EXE} -DDIR=${FREECUT_VALIDATOR_DIR}
              -DSTAMP=${FREECUT_VALIDATOR_STAMP} -P ${FREECUT_VALIDATOR_SOURCE}/npm_ci.cmake
      DEPENDS ${FREECUT_VALIDATOR_DIR}/package.json ${FREECUT_VALIDATOR_DIR}/package-lock.json
      COMMENT "npm ci: gltf-validator, @gltf-transform, draco3d into ${FREECUT_VALIDATOR_DIR}"
      VERBATIM)
    add_custom_target(freecut_gltf_validator ALL DEPENDS ${FREECUT_VALIDATOR_STAMP})
  else()
    message(STATUS "node or npm not found: the glTF validation tests will skip (and fail under CI=true)")
    set(FREECUT_NODE_EXE "")
  endif()
  # The demo's exported pieces go through the same tools (gltf_validation.h).
  foreach(suite freecut_gltf_tests freecut_demo_tests)
    if(TARGET ${suite})
      target_compile_definitions(${suite} PRIVATE
        FREECUT_NODE_EXE="${FREECUT_NODE_EXE}"
        FREECUT_VALIDATOR_DIR="${FREECUT_VALIDATOR_DIR}")
      if(TARGET freecut_gltf_validator)
        add_dependencies(${suite} freecut_gltf_validator)
      endif()
    endif()
  endforeach()
endif()
