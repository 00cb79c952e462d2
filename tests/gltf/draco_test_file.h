#pragma once
// Draco-compressed glTF files for the tests, made with Draco's own encoder
// (the C++ API) and laid out as KHR_draco_mesh_compression specifies.

#include <array>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include "freecut/cut/validate.h"
#include "gltf_builder.h"

namespace freecut::test {

using nlohmann::json;

inline constexpr int kPositionBits = 16;
inline constexpr int kNormalBits = 10;
inline constexpr int kUvBits = 12;

struct DracoStream {
    std::vector<char> bytes;
    int positionId = -1;
    int normalId = -1;
    int uvId = -1;
};

template <typename Vec>
inline int addDracoAttribute(draco::Mesh& target, draco::GeometryAttribute::Type type, const std::vector<Vec>& values) {
    constexpr int kWidth = Vec::length();
    draco::GeometryAttribute attribute;
    attribute.Init(type, nullptr, kWidth, draco::DT_FLOAT32, false, sizeof(float) * kWidth, 0);
    const int id = target.AddAttribute(attribute, /*identity_mapping=*/true, static_cast<std::uint32_t>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) {
        std::array<float, kWidth> components{};
        for (int c = 0; c < kWidth; ++c) components[static_cast<std::size_t>(c)] = static_cast<float>(values[i][c]);
        target.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), components.data());
    }
    return static_cast<int>(target.attribute(id)->unique_id());
}

/// `mesh` (positions, normals, uvs) compressed by Draco's encoder.
inline DracoStream encodeWithDraco(const Mesh& mesh) {
    draco::Mesh target;
    target.set_num_points(static_cast<std::uint32_t>(mesh.vertexCount()));
    DracoStream stream;
    std::vector<glm::vec3> positions(mesh.positions.begin(), mesh.positions.end());
    stream.positionId = addDracoAttribute(target, draco::GeometryAttribute::POSITION, positions);
    stream.normalId = addDracoAttribute(target, draco::GeometryAttribute::NORMAL, mesh.normals);
    stream.uvId = addDracoAttribute(target, draco::GeometryAttribute::TEX_COORD, mesh.uvs);
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        target.AddFace({draco::PointIndex(mesh.indices[3 * t]), draco::PointIndex(mesh.indices[3 * t + 1]),
                        draco::PointIndex(mesh.indices[3 * t + 2])});
    }
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, kPositionBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, kNormalBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, kUvBits);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeMeshToBuffer(target, &buffer);
    if (!status.ok()) return {};  // callers assert on the empty stream
    stream.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    return stream;
}

/// A glTF whose only primitive is `stream`, laid out as KHR_draco_mesh_compression specifies.
inline GltfBuilder dracoFile(const DracoStream& stream, const Mesh& mesh) {
    GltfBuilder file;
    const int view = file.addView(stream.bytes);
    const BoundingBox box = boundingBox(mesh);
    const int pos = file.addAccessor(-1, kFloat, "VEC3", mesh.vertexCount());
    file.json["accessors"][static_cast<std::size_t>(pos)]["min"] = {box.min.x, box.min.y, box.min.z};
    file.json["accessors"][static_cast<std::size_t>(pos)]["max"] = {box.max.x, box.max.y, box.max.z};
    const int nrm = file.addAccessor(-1, kFloat, "VEC3", mesh.vertexCount());
    const int uv = file.addAccessor(-1, kFloat, "VEC2", mesh.vertexCount());
    const int indices = file.addAccessor(-1, kUnsignedInt, "SCALAR", mesh.indices.size());
    json primitive{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                   {"indices", indices},
                   {"mode", kModeTriangles},
                   {"extensions",
                    {{"KHR_draco_mesh_compression",
                      {{"bufferView", view},
                       {"attributes",
                        {{"POSITION", stream.positionId}, {"NORMAL", stream.normalId}, {"TEXCOORD_0", stream.uvId}}}}}}}};
    file.json["meshes"].push_back({{"primitives", {primitive}}});
    file.json["extensionsUsed"] = {"KHR_draco_mesh_compression"};
    file.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    file.addScene({file.addNode({{"mesh", 0}, {"translation", {1, 0, 0}}})});
    return file;
}

}  // namespace freecut::test
