#pragma once
// Checks KHR_draco_mesh_compression primitives *before* tinygltf parses the
// file. tinygltf decodes Draco while it parses, and that code trusts the file:
// it indexes bufferViews, buffers and accessors named by the extension without
// bounds checks, dereferences a Draco attribute that may not exist, truncates
// indices to the declared component type, and ignores a failed decode. A
// malformed file must be an error message, not a crash, so every one of those
// assumptions is verified here first.

#include <cstddef>
#include <string>
#include <string_view>

namespace freecut::gltf::detail {

/// The glTF JSON plus, for a .glb, its BIN chunk (the only buffer whose bytes
/// are at hand before tinygltf resolves URIs).
struct PreflightInput {
    std::string_view json;
    const unsigned char* bin = nullptr;
    std::size_t binSize = 0;
};

/// Empty when every Draco primitive is safe to hand to tinygltf (or the file
/// has none, or its JSON does not parse, which tinygltf then reports); else
/// the reason, naming mesh and primitive. Draco streams stored in the GLB BIN
/// chunk are decoded to verify their attributes; streams in external or
/// data-URI buffers get the structural checks only.
[[nodiscard]] std::string checkDracoPrimitives(const PreflightInput& input);

}  // namespace freecut::gltf::detail
