// writeGlb / encodeGlb: write -> read round trips, and the file structure the
// glTF 2.0 spec (and the Khronos validator) require.

#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "gltf_test_meshes.h"
#include "test_support.h"

namespace freecut::test {
namespace {

using nlohmann::json;

json glbJson(const std::vector<unsigned char>& glb) {
    std::uint32_t length = 0;
    std::memcpy(&length, glb.data() + 12, 4);
    return json::parse(glb.begin() + 20, glb.begin() + 20 + length);
}

std::vector<unsigned char> encodeOrFail(const std::vector<gltf::ExportNode>& nodes, const gltf::WriteOptions& options = {}) {
    gltf::EncodeResult encoded = gltf::encodeGlb(nodes, options);
    EXPECT_TRUE(encoded.ok) << encoded.error;
    return encoded.bytes;
}

/// `p` rounded to float. Written through memory on purpose: GCC 12 -O2's SLP
/// vectoriser folds a (double)(float) round trip of two adjacent doubles into
/// a no-op, so glm::dvec3(glm::vec3(p)) would not round x and y.
glm::dvec3 asFloat(const glm::dvec3& p) {
    volatile float rounded[3] = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
    return {rounded[0], rounded[1], rounded[2]};
}

TEST(GltfWriter, RoundTripKeepsCountsPositionsAttributesAndSlots) {
    const Mesh original = attributedBox();
    const std::string path = (scratchDir() / "roundtrip.glb").string();
    const gltf::WriteResult written = gltf::writeGlb(path, {{"piece_0", original, glm::dvec3(0.0)}});
    ASSERT_TRUE(written.ok) << written.error;
    EXPECT_EQ(written.bytes, std::filesystem::file_size(path));

    const gltf::ReadResult read = gltf::readGltfFile(path);
    ASSERT_TRUE(read.ok) << read.error;
    const Mesh& mesh = read.mesh;
    ASSERT_EQ(mesh.vertexCount(), original.vertexCount());
    ASSERT_EQ(mesh.triangleCount(), original.triangleCount());
    EXPECT_EQ(mesh.indices, original.indices);
    EXPECT_EQ(mesh.materials, original.materials);
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        EXPECT_EQ(mesh.positions[v], asFloat(original.positions[v])) << "positions are stored as float, " << v;
        EXPECT_EQ(mesh.normals[v], original.normals[v]);
        EXPECT_EQ(mesh.uvs[v], original.uvs[v]);
        EXPECT_EQ(mesh.tangents[v], original.tangents[v]);
        EXPECT_EQ(mesh.colors[v], original.colors[v]);
    }
    EXPECT_TRUE(isValidSolid(analyzeMesh(mesh)));
}

TEST(GltfWriter, NodesKeepTheirTranslationAndOrder) {
    Mesh first = attributedBox();
    first.materials.clear();
    const glm::dvec3 offset(2.0, -1.0, 0.5);
    const std::vector<unsigned char> glb = encodeOrFail({{"a", first, glm::dvec3(0.0)}, {"b", first, offset}});
    const gltf::ReadResult read = gltf::readGltfMemory(glb, "nodes.glb");
    ASSERT_TRUE(read.ok) << read.error;
    ASSERT_EQ(read.mesh.vertexCount(), 2 * first.vertexCount());
    for (std::size_t v = 0; v < first.vertexCount(); ++v) {
        EXPECT_EQ(read.mesh.positions[v], asFloat(first.positions[v]));
        EXPECT_LT(glm::length(read.mesh.positions[first.vertexCount() + v] - (asFloat(first.positions[v]) + offset)), 1e-12);
    }
    const json document = glbJson(glb);
    EXPECT_EQ(document["nodes"][0]["name"], "a");
    EXPECT_FALSE(document["nodes"][0].contains("translation")) << "a zero translation is left out";
    EXPECT_EQ(document["nodes"][1]["translation"], json({2.0, -1.0, 0.5}));
    EXPECT_EQ(document["meshes"][1]["name"], "b");
}

TEST(GltfWriter, FileStructureIsValidGltf) {
    gltf::WriteOptions options;
    options.surface.textureImage = gltf::encodePng(2, 2, 3, std::vector<unsigned char>(12, 200));
    ASSERT_FALSE(options.surface.textureImage.empty());
    const std::vector<unsigned char> glb = encodeOrFail({{"piece", attributedBox(), glm::dvec3(0.0)}}, options);
    ASSERT_EQ(glb.size() % 4, 0u);
    const json document = glbJson(glb);

    EXPECT_EQ(document["asset"]["version"], "2.0");
    EXPECT_EQ(document["asset"]["generator"], "freecut");
    EXPECT_EQ(document["scene"], 0);
    ASSERT_EQ(document["meshes"][0]["primitives"].size(), 2u);
    const json& surface = document["meshes"][0]["primitives"][0];
    const json& interior = document["meshes"][0]["primitives"][1];
    EXPECT_EQ(document["materials"][surface["material"].get<int>()]["name"], "surface");
    EXPECT_EQ(document["materials"][interior["material"].get<int>()]["name"], "interior");
    for (const char* attribute : {"POSITION", "NORMAL", "TEXCOORD_0", "TANGENT", "COLOR_0"}) {
        EXPECT_TRUE(surface["attributes"].contains(attribute)) << attribute;
    }
    const json& position = document["accessors"][surface["attributes"]["POSITION"].get<int>()];
    EXPECT_EQ(position["componentType"], 5126);
    ASSERT_TRUE(position.contains("min") && position.contains("max")) << "required on POSITION";
    EXPECT_FLOAT_EQ(position["max"][2].get<float>(), 1.7f);
    EXPECT_EQ(document["accessors"][surface["indices"].get<int>()]["componentType"], 5125);

    for (const json& view : document["bufferViews"]) {
        EXPECT_EQ(view.value("byteOffset", 0) % 4, 0) << "views start 4-byte aligned";
        EXPECT_FALSE(view.contains("byteStride")) << "one accessor per view: no stride needed";
    }
    std::size_t targeted = 0;
    for (const json& view : document["bufferViews"]) targeted += view.contains("target") ? 1 : 0;
    EXPECT_EQ(targeted, document["bufferViews"].size() - 1) << "every view but the image's has a target";

    // The texture: an image in a bufferView, a texture and the material's baseColorTexture.
    const json& material = document["materials"][surface["material"].get<int>()];
    EXPECT_EQ(material["pbrMetallicRoughness"]["baseColorFactor"], json({0.8, 0.8, 0.8, 1.0}));
    EXPECT_EQ(material["pbrMetallicRoughness"]["baseColorTexture"]["index"], 0);
    EXPECT_EQ(document["images"][0]["mimeType"], "image/png");
    EXPECT_TRUE(document["images"][0].contains("bufferView"));
    EXPECT_FALSE(document["materials"][interior["material"].get<int>()]["pbrMetallicRoughness"].contains(
        "baseColorTexture"));
}

TEST(GltfWriter, EmptySlotsAreSkippedAndMissingNormalsRepaired) {
    Mesh mesh = attributedBox();
    mesh.materials.clear();  // all surface
    for (std::size_t v = 0; v < 4; ++v) mesh.normals[v] = glm::vec3(0.0f);  // as appendMesh fills a missing attribute
    const std::vector<unsigned char> glb = encodeOrFail({{"piece", mesh, glm::dvec3(0.0)}});
    const json document = glbJson(glb);
    EXPECT_EQ(document["meshes"][0]["primitives"].size(), 1u);
    EXPECT_EQ(document["materials"].size(), 1u) << "only used materials are written";

    const gltf::ReadResult read = gltf::readGltfMemory(glb, "repaired.glb");
    ASSERT_TRUE(read.ok) << read.error;
    for (std::size_t v = 0; v < 4; ++v) {
        EXPECT_NEAR(glm::length(read.mesh.normals[v]), 1.0f, 1e-6f) << "glTF requires unit normals";
        EXPECT_LT(glm::length(read.mesh.normals[v] - glm::vec3(-1, 0, 0)), 1e-6f) << "rebuilt from the flat face";
    }
}

TEST(GltfWriter, MeshesWithoutNormalsGetOutwardNormals) {
    Mesh mesh = attributedBox();
    mesh.normals.clear();  // e.g. a PLY or OFF input
    const gltf::ReadResult read = gltf::readGltfMemory(encodeOrFail({{"piece", mesh, glm::dvec3(0.0)}}), "n.glb");
    ASSERT_TRUE(read.ok) << read.error;
    ASSERT_TRUE(read.mesh.hasNormals()) << "every primitive has NORMAL";
    const glm::dvec3 centre = volumeProperties(mesh).centroid;
    for (std::size_t v = 0; v < read.mesh.vertexCount(); ++v) {
        EXPECT_NEAR(glm::length(read.mesh.normals[v]), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(glm::dvec3(read.mesh.normals[v]), read.mesh.positions[v] - centre), 0.0) << "outward";
    }
    gltf::WriteOptions asStored;
    asStored.computeMissingNormals = false;
    const gltf::ReadResult bare = gltf::readGltfMemory(encodeOrFail({{"piece", mesh, glm::dvec3(0.0)}}, asStored), "b.glb");
    ASSERT_TRUE(bare.ok) << bare.error;
    EXPECT_FALSE(bare.mesh.hasNormals());
}

TEST(GltfWriter, RenamedInteriorMaterialStillReadsAsInterior) {
    gltf::WriteOptions options;
    options.interior.name = "flesh";
    options.surface.name = "peel";
    const Mesh original = attributedBox();
    const gltf::ReadResult read = gltf::readGltfMemory(encodeOrFail({{"p", original, glm::dvec3(0.0)}}, options), "x");
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.materials, original.materials);
}

TEST(GltfWriter, OutputIsDeterministic) {
    const std::vector<gltf::ExportNode> nodes{{"piece", attributedBox(), glm::dvec3(1.0)}};
    EXPECT_EQ(encodeOrFail(nodes), encodeOrFail(nodes));
}

TEST(GltfWriter, NodeWithoutTrianglesHasNoMesh) {
    Mesh empty;
    const std::vector<unsigned char> glb = encodeOrFail({{"empty", empty, glm::dvec3(0.0)}});
    const json document = glbJson(glb);
    EXPECT_FALSE(document["nodes"][0].contains("mesh"));
    EXPECT_FALSE(document.contains("buffers")) << "no zero-length buffer";
    EXPECT_NE(gltf::readGltfMemory(glb, "e").error.find("no triangles"), std::string::npos);
}

TEST(GltfWriter, InvalidInputIsAnErrorNotACrash) {
    Mesh broken = attributedBox();
    broken.indices.back() = 1000;
    const gltf::WriteResult result = gltf::writeGlb((scratchDir() / "broken.glb").string(), {{"bad", broken, {}}});
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.error.find("node 'bad'"), std::string::npos) << result.error;

    Mesh huge = attributedBox();
    huge.positions[0].x = 1e300;  // overflows float
    EXPECT_FALSE(gltf::encodeGlb({{"huge", huge, {}}}).ok);

    const gltf::WriteResult unwritable = gltf::writeGlb("/nonexistent/dir/x.glb", {{"p", attributedBox(), {}}});
    EXPECT_FALSE(unwritable.ok);
    EXPECT_NE(unwritable.error.find("/nonexistent/dir/x.glb"), std::string::npos) << unwritable.error;

}

TEST(GltfWriter, DracoOptionWritesTheRequiredExtension) {
    gltf::WriteOptions draco;
    draco.draco = true;
    const gltf::EncodeResult encoded = gltf::encodeGlb({{"p", attributedBox(), {}}}, draco);
    ASSERT_TRUE(encoded.ok) << encoded.error;
    const std::string text(encoded.bytes.begin(), encoded.bytes.end());
    EXPECT_NE(text.find(R"("extensionsRequired":["KHR_draco_mesh_compression"])"), std::string::npos);
    const gltf::ReadResult back = gltf::readGltfMemory(encoded.bytes, "box-draco.glb");
    ASSERT_TRUE(back.ok) << back.error;
    EXPECT_EQ(back.mesh.triangleCount(), attributedBox().triangleCount());
}

TEST(GltfWriter, EncodePngRejectsBadInput) {
    EXPECT_TRUE(gltf::encodePng(0, 2, 3, {}).empty());
    EXPECT_TRUE(gltf::encodePng(2, 2, 5, std::vector<unsigned char>(20)).empty());
    EXPECT_TRUE(gltf::encodePng(2, 2, 3, std::vector<unsigned char>(11)).empty());
    const std::vector<unsigned char> png = gltf::encodePng(1, 1, 4, {1, 2, 3, 4});
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(png[1], 'P');
    EXPECT_EQ(png, gltf::encodePng(1, 1, 4, {1, 2, 3, 4}));
}

}  // namespace
}  // namespace freecut::test
