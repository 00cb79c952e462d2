#pragma once
// How MaterialSlot survives a trip through a glTF file. The writer names the
// materials as WriteOptions says and also tags the interior one in its
// extras, so a renamed interior material is still recognised on reading;
// files from elsewhere are recognised by the name "interior".

#include <string>

#include "tinygltf_config.h"

namespace freecut::gltf::detail {

inline constexpr const char* kInteriorMaterialName = "interior";
inline constexpr const char* kSlotExtrasKey = "freecut_slot";
inline constexpr const char* kInteriorSlotTag = "interior";
inline constexpr const char* kSurfaceSlotTag = "surface";

/// True when material `index` (may be -1 or out of range: then false) is the interior slot.
[[nodiscard]] inline bool isInteriorMaterial(const tinygltf::Model& model, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.materials.size()) return false;
    const tinygltf::Material& material = model.materials[static_cast<std::size_t>(index)];
    const tinygltf::Value& extras = material.extras;
    if (extras.IsObject() && extras.Has(kSlotExtrasKey)) {
        const tinygltf::Value& tag = extras.Get(kSlotExtrasKey);
        return tag.IsString() && tag.Get<std::string>() == kInteriorSlotTag;
    }
    return material.name == kInteriorMaterialName;
}

}  // namespace freecut::gltf::detail
