#include "draco_preflight.h"

#include <cstdint>
#include <limits>
#include <memory>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/core/draco_types.h>
#include <draco/mesh/mesh.h>
#include <nlohmann/json.hpp>

#include "format_error.h"

namespace freecut::gltf::detail {

namespace {

using Json = nlohmann::json;

constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";
constexpr int kUnsignedByte = 5121;
constexpr int kUnsignedShort = 5123;
constexpr int kUnsignedInt = 5125;

/// `object[key]` when it is an integer in [0, limit); otherwise fails with `what`.
std::size_t indexIn(const Json& object, const char* key, std::size_t limit, const std::string& what) {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_integer() || it->get<std::int64_t>() < 0 ||
        static_cast<std::uint64_t>(it->get<std::int64_t>()) >= limit) {
        fail(what + ": '" + key + "' is missing or out of range");
    }
    return static_cast<std::size_t>(it->get<std::int64_t>());
}

std::uint64_t unsignedOr(const Json& object, const char* key, std::uint64_t fallback) {
    const auto it = object.find(key);
    return it != object.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : fallback;
}

const Json& arrayOf(const Json& root, const char* key) {
    static const Json kEmpty = Json::array();
    const auto it = root.find(key);
    return it != root.end() && it->is_array() ? *it : kEmpty;
}

/// Where a Draco stream's bytes are, as far as the JSON says.
struct DracoStream {
    std::size_t buffer = 0;
    std::uint64_t offset = 0;
    std::uint64_t length = 0;
};

DracoStream locateStream(const Json& root, const Json& extension, const std::string& what) {
    const Json& views = arrayOf(root, "bufferViews");
    const Json& buffers = arrayOf(root, "buffers");
    const Json& view = views[indexIn(extension, "bufferView", views.size(), what)];
    if (!view.is_object()) fail(what + ": its bufferView is not an object");
    DracoStream stream;
    stream.buffer = indexIn(view, "buffer", buffers.size(), what + " (bufferView)");
    stream.offset = unsignedOr(view, "byteOffset", 0);
    stream.length = unsignedOr(view, "byteLength", 0);
    const std::uint64_t bufferLength = buffers[stream.buffer].is_object()
                                           ? unsignedOr(buffers[stream.buffer], "byteLength", 0)
                                           : 0;
    if (stream.offset > bufferLength || stream.length > bufferLength - stream.offset) {
        fail(what + ": its bufferView exceeds buffer " + std::to_string(stream.buffer));
    }
    return stream;
}

/// The accessor the primitive names for `semantic`, which the Draco decoder will overwrite.
const Json& primitiveAccessor(const Json& root, const Json& primitive, const std::string& semantic,
                              const std::string& what) {
    const Json& accessors = arrayOf(root, "accessors");
    const auto attributes = primitive.find("attributes");
    if (attributes == primitive.end() || !attributes->is_object() || !attributes->contains(semantic)) {
        fail(what + ": Draco attribute " + semantic + " is not an attribute of the primitive");
    }
    const Json& accessor = accessors[indexIn(*attributes, semantic.c_str(), accessors.size(), what)];
    if (!accessor.is_object()) fail(what + ": accessor of " + semantic + " is not an object");
    return accessor;
}

std::size_t componentBytes(const Json& accessor) {
    switch (unsignedOr(accessor, "componentType", 0)) {
        case 5120: case 5121: return 1;
        case 5122: case 5123: return 2;
        case 5125: case 5126: return 4;
        default: return 0;
    }
}

/// Decodes the stream and checks what tinygltf will assume of the result.
void verifyDecodedStream(const Json& root, const Json& primitive, const Json& extension,
                         const unsigned char* bytes, std::size_t size, const std::string& what) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), size);
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) fail(what + ": Draco decoding failed: " + decoded.status().error_msg_string());
    const std::unique_ptr<draco::Mesh>& mesh = decoded.value();
    if (mesh->num_faces() == 0) fail(what + ": the Draco stream has no triangles");

    if (primitive.contains("indices")) {
        const Json& accessor = arrayOf(root, "accessors")[indexIn(primitive, "indices",
                                                                  arrayOf(root, "accessors").size(), what)];
        const auto type = unsignedOr(accessor, "componentType", 0);
        const std::uint64_t maxIndex = type == kUnsignedByte    ? std::numeric_limits<std::uint8_t>::max()
                                       : type == kUnsignedShort ? std::numeric_limits<std::uint16_t>::max()
                                                                : std::numeric_limits<std::uint32_t>::max();
        if (mesh->num_points() > 0 && mesh->num_points() - 1 > maxIndex) {
            fail(what + ": the Draco stream has more vertices than its index type can address");
        }
    }
    for (const auto& [semantic, id] : extension["attributes"].items()) {
        const draco::PointAttribute* attribute = mesh->GetAttributeByUniqueId(id.get<std::uint32_t>());
        if (attribute == nullptr) fail(what + ": Draco attribute " + semantic + " is not in the stream");
        const Json& accessor = primitiveAccessor(root, primitive, semantic, what);
        // tinygltf writes the values tightly packed in the accessor's component
        // type but declares Draco's own stride: the two must agree.
        const auto packed = static_cast<std::int64_t>(componentBytes(accessor) * attribute->num_components());
        if (attribute->byte_offset() != 0 || attribute->byte_stride() != packed) {
            fail(what + ": Draco attribute " + semantic + " does not match its accessor's component type");
        }
    }
}

// tinygltf sizes each decoded buffer by its accessor's component size,
// which it takes as -1 for a component type it does not know: a size near
// 2^32 or 2^64 (an index accessor of type 5127 asked for 4 GiB). So the
// types are checked before any stream is decoded, wherever its bytes are.
void checkComponentTypes(const Json& root, const Json& primitive, const Json& attributes, const std::string& what) {
    for (const auto& [semantic, id] : attributes.items()) {
        if (!id.is_number_unsigned()) fail(what + ": Draco attribute id of " + semantic + " is not an integer");
        if (componentBytes(primitiveAccessor(root, primitive, semantic, what)) == 0) {
            fail(what + ": the accessor of Draco attribute " + semantic + " has no valid component type");
        }
    }
    if (!primitive.contains("indices")) return;
    const Json& accessors = arrayOf(root, "accessors");
    const Json& indices = accessors[indexIn(primitive, "indices", accessors.size(), what)];
    const auto type = indices.is_object() ? unsignedOr(indices, "componentType", 0) : 0;
    if (type != kUnsignedByte && type != kUnsignedShort && type != kUnsignedInt) {
        fail(what + ": its indices' component type is not an unsigned byte, short or int");
    }
}

void checkPrimitive(const Json& root, const Json& primitive, const PreflightInput& input, const std::string& what) {
    const Json& extension = primitive["extensions"][kDracoExtension];
    if (!extension.is_object()) fail(what + ": the extension is not an object");
    const auto attributes = extension.find("attributes");
    if (attributes == extension.end() || !attributes->is_object()) fail(what + ": 'attributes' is missing");
    checkComponentTypes(root, primitive, *attributes, what);

    const DracoStream stream = locateStream(root, extension, what);
    const Json& buffer = arrayOf(root, "buffers")[stream.buffer];
    const bool inBinChunk = stream.buffer == 0 && input.bin != nullptr && !buffer.contains("uri");
    if (!inBinChunk) return;  // bytes not at hand yet; tinygltf's own size checks apply
    if (stream.offset > input.binSize || stream.length > input.binSize - stream.offset) {
        fail(what + ": its bufferView exceeds the BIN chunk");
    }
    verifyDecodedStream(root, primitive, extension, input.bin + stream.offset, static_cast<std::size_t>(stream.length),
                        what);
}

bool hasDracoExtension(const Json& primitive) {
    const auto extensions = primitive.find("extensions");
    return extensions != primitive.end() && extensions->is_object() && extensions->contains(kDracoExtension);
}

}  // namespace

std::string checkDracoPrimitives(const PreflightInput& input) {
    // Cheap test first: files without the extension skip the JSON parse.
    if (input.json.find(kDracoExtension) == std::string_view::npos) return {};
    const Json root = Json::parse(input.json.begin(), input.json.end(), nullptr, /*allow_exceptions=*/false);
    if (!root.is_object()) return {};
    try {
        const Json& meshes = arrayOf(root, "meshes");
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            if (!meshes[m].is_object()) continue;
            const Json& primitives = arrayOf(meshes[m], "primitives");
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                if (!primitives[p].is_object() || !hasDracoExtension(primitives[p])) continue;
                checkPrimitive(root, primitives[p], input,
                               "mesh " + std::to_string(m) + " primitive " + std::to_string(p) + " (" +
                                   kDracoExtension + ")");
            }
        }
    } catch (const FormatError& error) {
        return error.what();
    }
    return {};
}

}  // namespace freecut::gltf::detail
