#pragma once
// The input's materials, for re-export: glTF materials become MaterialDesc
// (factors and the base-colour texture's encoded bytes).

#include <optional>
#include <string>
#include <vector>

#include "freecut/gltf/gltf.h"
#include "tinygltf_config.h"

namespace freecut::gltf::detail {

/// The tinygltf image loader callback that keeps each image's encoded bytes
/// (PNG, JPEG, ...) undecoded in Image::image: geometry needs no pixels, a
/// broken texture must not make the mesh unreadable, and re-export embeds the
/// bytes as they are.
bool keepEncodedImage(tinygltf::Image* image, int imageIndex, std::string* error, std::string* warning,
                      int requestedWidth, int requestedHeight, const unsigned char* bytes, int size, void* user);

/// Which material each triangle primitive uses, in scene order.
struct PrimitiveMaterial {
    int material = -1;      ///< index into model.materials, -1 for none
    bool interior = false;  ///< the primitive's triangles are in the Interior slot
};

struct SceneMaterials {
    std::optional<MaterialDesc> surface;
    std::optional<MaterialDesc> interior;
};

/// The first material of each slot among `used`; a warning when the surface
/// slot has several different materials (the cutter keeps one per slot) or a
/// texture is neither PNG nor JPEG (then the material is kept without it).
[[nodiscard]] SceneMaterials sceneMaterials(const tinygltf::Model& model, const std::vector<PrimitiveMaterial>& used,
                                            std::vector<std::string>& warnings);

}  // namespace freecut::gltf::detail
