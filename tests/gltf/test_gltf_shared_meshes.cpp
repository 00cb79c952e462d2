// Reading the Khronos samples in ../shared/meshes: counts as documented in
// its README, node transforms applied, closed after welding.

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "freecut/cut/validate.h"
#include "freecut/gltf/gltf.h"
#include "test_support.h"

namespace freecut::test {
namespace {

/// The JSON chunk of a .glb, to compare against what the reader produced.
nlohmann::json glbJson(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    return nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
}

TEST(GltfSharedMeshes, DuckHasDocumentedCountsAndNodeScale) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const auto path = sharedMesh("Duck.glb");
    const gltf::ReadResult read = gltf::readGltfFile(path.string());
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 4212u);
    EXPECT_EQ(read.mesh.vertexCount(), 2399u);
    EXPECT_TRUE(read.mesh.hasNormals());
    EXPECT_TRUE(read.mesh.hasUVs());
    EXPECT_TRUE(read.mesh.materials.empty()) << "the Duck's material is not the interior slot";

    const MeshReport report = analyzeMesh(read.mesh);
    EXPECT_EQ(report.vertices, 2108u) << "welded positions, per the README";
    EXPECT_TRUE(report.closed);
    EXPECT_TRUE(report.manifold);
    EXPECT_TRUE(report.oriented);
    EXPECT_GT(report.volume, 0.0);

    // The root node scales by 0.01: the bbox is 0.01 of the raw accessor range.
    const nlohmann::json json = glbJson(path);
    const auto& positions = json["accessors"][2];
    ASSERT_EQ(json["meshes"][0]["primitives"][0]["attributes"]["POSITION"], 2);
    constexpr double kDuckScale = 0.01;
    constexpr double kTolerance = 1e-6;  // the file stores the scale as a float
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(report.bbox.min[axis], kDuckScale * positions["min"][axis].get<double>(), kTolerance);
        EXPECT_NEAR(report.bbox.max[axis], kDuckScale * positions["max"][axis].get<double>(), kTolerance);
    }
    for (const glm::vec3& normal : read.mesh.normals) {
        ASSERT_NEAR(glm::length(normal), 1.0f, 1e-5f) << "normals are renormalised after the scale";
    }
}

TEST(GltfSharedMeshes, BoxTexturedIsAClosedUnitBox) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const gltf::ReadResult read = gltf::readGltfFile(sharedMesh("BoxTextured.glb").string());
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.mesh.triangleCount(), 12u);
    EXPECT_EQ(read.mesh.vertexCount(), 24u);
    const MeshReport report = analyzeMesh(read.mesh);
    EXPECT_EQ(report.vertices, 8u);
    EXPECT_TRUE(isValidSolid(report));
    // A unit cube, rotated -90 degrees about x by its parent node.
    EXPECT_NEAR(report.volume, 1.0, 1e-12);
    EXPECT_NEAR(report.area, 6.0, 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(report.bbox.min[axis], -0.5, 1e-12);
        EXPECT_NEAR(report.bbox.max[axis], 0.5, 1e-12);
    }
}

TEST(GltfSharedMeshes, ReadingFromMemoryMatchesReadingTheFile) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const auto path = sharedMesh("BoxTextured.glb");
    std::ifstream file(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    const gltf::ReadResult fromMemory = gltf::readGltfMemory(bytes, "box");
    const gltf::ReadResult fromFile = gltf::readGltfFile(path.string());
    ASSERT_TRUE(fromMemory.ok) << fromMemory.error;
    ASSERT_TRUE(fromFile.ok) << fromFile.error;
    EXPECT_EQ(fromMemory.mesh.positions, fromFile.mesh.positions);
    EXPECT_EQ(fromMemory.mesh.indices, fromFile.mesh.indices);
}

}  // namespace
}  // namespace freecut::test
