#pragma once
// The one place that decides how tinygltf is configured. Every translation
// unit of freecut_gltf includes tinygltf through this header so that the
// declarations match the implementation compiled in tinygltf_impl.cpp.

// Draco decoding happens inside tinygltf's parser (KHR_draco_mesh_compression).
#define TINYGLTF_ENABLE_DRACO
// Lambdas instead of std::function in the parser: no heap allocation per array.
#define TINYGLTF_USE_CPP14

// tinygltf, nlohmann::json and stb are third-party: their warnings are not ours.
#pragma GCC system_header
#include <tiny_gltf.h>
