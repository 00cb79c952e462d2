#include "material_read.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace freecut::gltf::detail {

namespace {

constexpr std::array<unsigned char, 8> kPngSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
constexpr std::array<unsigned char, 3> kJpegSignature{0xFF, 0xD8, 0xFF};

template <std::size_t N>
bool startsWith(const std::vector<unsigned char>& bytes, const std::array<unsigned char, N>& signature) {
    return bytes.size() >= N && std::equal(signature.begin(), signature.end(), bytes.begin());
}

/// By content, not by the file's claim: URIs often carry no mimeType.
const char* imageMimeType(const std::vector<unsigned char>& bytes) {
    if (startsWith(bytes, kPngSignature)) return "image/png";
    if (startsWith(bytes, kJpegSignature)) return "image/jpeg";
    return nullptr;
}

/// An image's encoded bytes: from its bufferView, checked against the buffer
/// (a corrupt file may point past it: then none), or as loaded from its URI.
std::vector<unsigned char> imageBytes(const tinygltf::Model& model, const tinygltf::Image& image) {
    if (image.bufferView < 0) return image.image;
    if (static_cast<std::size_t>(image.bufferView) >= model.bufferViews.size()) return {};
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(image.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) return {};
    const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) return {};
    const auto first = data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset);
    return {first, first + static_cast<std::ptrdiff_t>(view.byteLength)};
}

/// The encoded bytes of texture `index` when it is a PNG or JPEG; a warning otherwise.
void attachTexture(const tinygltf::Model& model, int index, MaterialDesc& desc, std::vector<std::string>& warnings) {
    if (index < 0) return;
    const auto textureIndex = static_cast<std::size_t>(index);
    if (textureIndex >= model.textures.size()) {
        warnings.push_back("material '" + desc.name + "' refers to missing texture " + std::to_string(index));
        return;
    }
    const int source = model.textures[textureIndex].source;
    if (source < 0 || static_cast<std::size_t>(source) >= model.images.size()) {
        warnings.push_back("texture " + std::to_string(index) + " has no image");
        return;
    }
    const std::vector<unsigned char> bytes = imageBytes(model, model.images[static_cast<std::size_t>(source)]);
    const char* mimeType = imageMimeType(bytes);
    if (mimeType == nullptr) {
        warnings.push_back("material '" + desc.name + "': texture image " + std::to_string(source) +
                           " is not PNG or JPEG; the material is kept without it");
        return;
    }
    desc.textureImage = bytes;
    desc.textureMimeType = mimeType;
}

float factor(const std::vector<double>& values, std::size_t i, float fallback) {
    return i < values.size() ? static_cast<float>(values[i]) : fallback;
}

MaterialDesc describe(const tinygltf::Model& model, int index, std::vector<std::string>& warnings) {
    const tinygltf::Material& material = model.materials[static_cast<std::size_t>(index)];
    const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
    MaterialDesc desc;
    desc.name = material.name;
    desc.baseColor = {factor(pbr.baseColorFactor, 0, 1.0f), factor(pbr.baseColorFactor, 1, 1.0f),
                      factor(pbr.baseColorFactor, 2, 1.0f), factor(pbr.baseColorFactor, 3, 1.0f)};
    desc.metallic = static_cast<float>(pbr.metallicFactor);
    desc.roughness = static_cast<float>(pbr.roughnessFactor);
    attachTexture(model, pbr.baseColorTexture.index, desc, warnings);
    return desc;
}

bool isMaterial(const tinygltf::Model& model, int index) {
    return index >= 0 && static_cast<std::size_t>(index) < model.materials.size();
}

}  // namespace

bool keepEncodedImage(tinygltf::Image* image, int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    // A bufferView image arrives unchecked (tinygltf trusts its offset and
    // length): its bytes are read later, bounds-checked (imageBytes).
    if (image == nullptr || image->bufferView >= 0) return true;
    if (bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

SceneMaterials sceneMaterials(const tinygltf::Model& model, const std::vector<PrimitiveMaterial>& used,
                              std::vector<std::string>& warnings) {
    SceneMaterials materials;
    int surfaceIndex = -1;
    bool severalSurfaces = false;
    for (const PrimitiveMaterial& primitive : used) {
        if (!isMaterial(model, primitive.material)) continue;
        std::optional<MaterialDesc>& slot = primitive.interior ? materials.interior : materials.surface;
        if (!primitive.interior && surfaceIndex >= 0 && primitive.material != surfaceIndex) severalSurfaces = true;
        if (slot) continue;
        slot = describe(model, primitive.material, warnings);
        if (!primitive.interior) surfaceIndex = primitive.material;
    }
    if (severalSurfaces) {
        warnings.push_back("the scene has several surface materials; pieces keep the first ('" +
                           materials.surface->name + "')");
    }
    return materials;
}

}  // namespace freecut::gltf::detail
