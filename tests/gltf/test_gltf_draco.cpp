// KHR_draco_mesh_compression reading: files made here with Draco's own
// encoder (the C++ API), decoded by tinygltf inside the reader, plus the
// malformed Draco files that the reader's preflight must turn into errors.

#include <fstream>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "gltf_builder.h"
#include "gltf_test_meshes.h"
#include "test_support.h"

namespace freecut::test {
namespace {

using nlohmann::json;

constexpr int kPositionBits = 16;
constexpr int kNormalBits = 10;
constexpr int kUvBits = 12;

struct DracoStream {
    std::vector<char> bytes;
    int positionId = -1;
    int normalId = -1;
    int uvId = -1;
};

template <typename Vec>
int addDracoAttribute(draco::Mesh& target, draco::GeometryAttribute::Type type, const std::vector<Vec>& values) {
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
DracoStream encodeWithDraco(const Mesh& mesh) {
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
    EXPECT_TRUE(status.ok()) << status.error_msg_string();
    stream.bytes.assign(buffer.data(), buffer.data() + buffer.size());
    return stream;
}

/// A glTF whose only primitive is `stream`, laid out as KHR_draco_mesh_compression specifies.
GltfBuilder dracoFile(const DracoStream& stream, const Mesh& mesh) {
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

json& dracoExtension(GltfBuilder& file) {
    return file.json["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
}

void expectDecodedBox(const gltf::ReadResult& read, const Mesh& original) {
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), original.triangleCount());
    ASSERT_TRUE(read.mesh.hasNormals() && read.mesh.hasUVs());
    const MeshReport report = analyzeMesh(read.mesh);
    EXPECT_TRUE(isValidSolid(report)) << "quantisation keeps coincident positions coincident";
    const glm::dvec3 size = 2.0 * glm::dvec3(0.1, 0.35, 1.7);
    const double quantum = 2.0 * 1.7 / ((1 << kPositionBits) - 1);  // largest extent over the grid
    EXPECT_NEAR(report.volume, size.x * size.y * size.z, 3.0 * quantum * (size.x * size.y + size.y * size.z + size.x * size.z));
    EXPECT_NEAR(report.bbox.min.x, 1.0 - 0.1, quantum) << "node translation applied after decoding";
    for (const glm::vec3& n : read.mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-2f);
}

TEST(GltfDraco, DecodesAGlbMadeWithTheDracoEncoder) {
    const Mesh box = attributedBox();
    const gltf::ReadResult read = gltf::readGltfMemory(dracoFile(encodeWithDraco(box), box).glb(), "draco.glb");
    expectDecodedBox(read, box);
}

TEST(GltfDraco, DecodesAGltfWithAnExternalDracoBuffer) {
    const Mesh box = attributedBox();
    const GltfBuilder file = dracoFile(encodeWithDraco(box), box);
    const auto dir = scratchDir() / "draco-external";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "box.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(file.bin.data()), static_cast<std::streamsize>(file.bin.size()));
    std::ofstream(dir / "box.gltf") << file.gltfText("box.bin");
    expectDecodedBox(gltf::readGltfFile((dir / "box.gltf").string()), box);
}

void expectDracoFailure(GltfBuilder file, const std::string& reason) {
    const gltf::ReadResult read = gltf::readGltfMemory(file.glb(), "bad-draco.glb");
    EXPECT_FALSE(read.ok);
    EXPECT_NE(read.error.find("bad-draco.glb: "), std::string::npos) << read.error;
    EXPECT_NE(read.error.find(reason), std::string::npos) << "expected '" << reason << "' in: " << read.error;
}

TEST(GltfDraco, CorruptStreamIsAnError) {
    const Mesh box = attributedBox();
    DracoStream stream = encodeWithDraco(box);
    std::fill(stream.bytes.begin() + 8, stream.bytes.end(), '\x7f');
    expectDracoFailure(dracoFile(stream, box), "Draco decoding failed");
}

TEST(GltfDraco, ExtensionNamingMissingDataIsAnError) {
    const Mesh box = attributedBox();
    const DracoStream stream = encodeWithDraco(box);

    GltfBuilder unknownAttribute = dracoFile(stream, box);
    dracoExtension(unknownAttribute)["attributes"]["NORMAL"] = 99;
    expectDracoFailure(unknownAttribute, "Draco attribute NORMAL is not in the stream");

    GltfBuilder missingView = dracoFile(stream, box);
    dracoExtension(missingView)["bufferView"] = 42;
    expectDracoFailure(missingView, "'bufferView' is missing or out of range");

    GltfBuilder strayAttribute = dracoFile(stream, box);
    dracoExtension(strayAttribute)["attributes"]["COLOR_0"] = stream.uvId;
    expectDracoFailure(strayAttribute, "COLOR_0 is not an attribute of the primitive");

    GltfBuilder badAccessor = dracoFile(stream, box);
    badAccessor.json["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 77;
    expectDracoFailure(badAccessor, "out of range");

    GltfBuilder shortNormals = dracoFile(stream, box);
    shortNormals.json["accessors"][1]["componentType"] = kUnsignedShort;  // NORMAL as shorts: stride mismatch
    expectDracoFailure(shortNormals, "does not match its accessor's component type");
}

}  // namespace
}  // namespace freecut::test
