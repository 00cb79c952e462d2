// Mesh -> GPU vertex and index data, without GL.
#include <gtest/gtest.h>

#include <cmath>

#include "freecut/engine/render/gpu_mesh_data.h"
#include "primitives.h"

namespace freecut::engine {
namespace {

// Float normals from double positions: unit length to a few float ulps.
constexpr float kUnitLengthTolerance = 1e-5f;

float length(const float* v) {
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

Mesh boxWithInteriorTriangles() {
    Mesh mesh = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0));
    mesh.materials.assign(mesh.triangleCount(), MaterialSlot::Surface);
    for (std::size_t t = 0; t < mesh.triangleCount(); t += 3) mesh.materials[t] = MaterialSlot::Interior;
    return mesh;
}

TEST(GpuMeshData, IndexRangesGroupTrianglesBySlot) {
    const Mesh mesh = boxWithInteriorTriangles();
    const GpuMeshData data = buildGpuMeshData(mesh, {MissingNormals::Smooth});
    std::size_t interiorTriangles = 0;
    for (MaterialSlot slot : mesh.materials) interiorTriangles += slot == MaterialSlot::Interior;
    EXPECT_EQ(data.interior.count, 3 * interiorTriangles);
    EXPECT_EQ(data.surface.first, 0u);
    EXPECT_EQ(data.surface.count + data.interior.count, mesh.indices.size());
    EXPECT_EQ(data.interior.first, data.surface.count);
    // Each interior range triangle is one of the mesh's interior triangles (same vertex ids).
    for (std::uint32_t i = data.interior.first; i < data.interior.first + data.interior.count; i += 3) {
        bool found = false;
        for (std::size_t t = 0; t < mesh.triangleCount() && !found; ++t) {
            found = mesh.materials[t] == MaterialSlot::Interior && mesh.indices[3 * t] == data.indices[i] &&
                    mesh.indices[3 * t + 1] == data.indices[i + 1] && mesh.indices[3 * t + 2] == data.indices[i + 2];
        }
        EXPECT_TRUE(found) << "index " << i;
    }
}

TEST(GpuMeshData, FlatNormalsGiveEachTriangleItsOwnUnitFaceNormal) {
    const Mesh mesh = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0));
    ASSERT_FALSE(mesh.hasNormals());
    const GpuMeshData data = buildGpuMeshData(mesh, {MissingNormals::Flat});
    ASSERT_EQ(data.vertices.size(), mesh.indices.size());
    for (std::size_t i = 0; i < data.indices.size(); i += 3) {
        const GpuVertex& a = data.vertices[data.indices[i]];
        EXPECT_NEAR(length(a.normal), 1.0f, kUnitLengthTolerance);
        // A box face normal is one axis: the largest component is +-1.
        EXPECT_NEAR(std::max({std::abs(a.normal[0]), std::abs(a.normal[1]), std::abs(a.normal[2])}), 1.0f,
                    kUnitLengthTolerance);
        for (int corner = 1; corner < 3; ++corner) {
            const GpuVertex& other = data.vertices[data.indices[i + corner]];
            for (int k = 0; k < 3; ++k) EXPECT_EQ(other.normal[k], a.normal[k]);
        }
    }
}

TEST(GpuMeshData, SmoothNormalsKeepTheVerticesAndPointOutwards) {
    const Mesh mesh = test::makeUVSphere(1.0, 12, 16);
    const GpuMeshData data = buildGpuMeshData(mesh, {MissingNormals::Smooth});
    ASSERT_EQ(data.vertices.size(), mesh.vertexCount());
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const GpuVertex& vertex = data.vertices[v];
        EXPECT_NEAR(length(vertex.normal), 1.0f, kUnitLengthTolerance);
        const float outward = vertex.normal[0] * vertex.position[0] + vertex.normal[1] * vertex.position[1] +
                              vertex.normal[2] * vertex.position[2];
        EXPECT_GT(outward, 0.9f) << "vertex " << v;
    }
}

TEST(GpuMeshData, StoredAttributesPassThrough) {
    Mesh mesh = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0));
    mesh.normals.assign(mesh.vertexCount(), glm::vec3(0.0f, 0.0f, 1.0f));
    mesh.uvs.assign(mesh.vertexCount(), glm::vec2(0.25f, 0.75f));
    mesh.colors.assign(mesh.vertexCount(), glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    const GpuMeshData data = buildGpuMeshData(mesh);
    ASSERT_EQ(data.vertices.size(), mesh.vertexCount());
    EXPECT_EQ(data.vertices[3].normal[2], 1.0f);
    EXPECT_EQ(data.vertices[3].uv[1], 0.75f);
    EXPECT_EQ(data.vertices[3].color[1], 0.25f);
    EXPECT_EQ(data.vertices[3].position[0], static_cast<float>(mesh.positions[3].x));
}

TEST(GpuMeshData, EmptyAndInvalidMeshesGiveNothing) {
    EXPECT_TRUE(buildGpuMeshData(Mesh{}).indices.empty());
    Mesh broken = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0));
    broken.indices.back() = 1000;  // out of range
    const GpuMeshData data = buildGpuMeshData(broken);
    EXPECT_TRUE(data.indices.empty());
    EXPECT_TRUE(data.vertices.empty());
    EXPECT_EQ(data.surface.count + data.interior.count, 0u);
}

}  // namespace
}  // namespace freecut::engine
