cmake_minimum_required(VERSION 3.20)
project(freecut VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(FREECUT_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FREECUT_TOP_LEVEL ON)
endif()

option(FREECUT_BUILD_TESTS "Build the GoogleTest suites" ${FREECUT_TOP_LEVEL})
option(FREECUT_BUILD_DEMO "Build the demo game" ${FREECUT_TOP_LEVEL})
option(FREECUT_BUILD_TOOLS "Build the command-line tools" ${FREECUT_TOP_LEVEL})
option(FREECUT_BUILD_ENGINE "Build the engine runtime (engine/)" ${FREECUT_TOP_LEVEL})
option(FREECUT_BUILD_RENDER "Build the engine's renderer (GLFW + OpenGL; needs FREECUT_BUILD_ENGINE)" ${FREECUT_TOP_LEVEL})
option(FREECUT_ASSERTS "Keep freecut's internal asserts (programmer errors) on in Release" ON)
option(FREECUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FREECUT_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; implies ASan + UBSan)" OFF)

# Warnings for our own targets only (third-party headers are included as SYSTEM).
add_library(freecut_warnings INTERFACE)
target_compile_options(freecut_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

# GCC 12.2's SLP vectoriser drops the rounding in double(float(x)) for two
# adjacent doubles at -O2 and above (float round trips silently become
# no-ops), which breaks anything that relies on float-quantised positions
# (export, welding after compression). Off for the whole project.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-fno-tree-slp-vectorize)
endif()

if(FREECUT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Fuzzing instruments every library (coverage for libFuzzer, ASan, UBSan);
# the harnesses alone link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(FREECUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FREECUT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Asserts stay on in tests: Release keeps -O3 but drops NDEBUG only where we ask (see tests/).
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(modules/cut)
add_subdirectory(modules/gltf)
add_subdirectory(modules/io)
if(FREECUT_BUILD_ENGINE)
  add_subdirectory(engine)
endif()

if(FREECUT_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FREECUT_BUILD_DEMO)
  add_subdirectory(demo)
endif()
if(FREECUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FREECUT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
