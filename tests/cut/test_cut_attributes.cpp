// Attributes are interpolated onto every new vertex; the input is never touched.

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "primitives.h"

namespace freecut {
namespace {

Stroke wavyWorldStroke() {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    for (int i = 0; i <= 20; ++i) {
        const double x = -2.0 + 4.0 * i / 20.0;
        stroke.world.curve.emplace_back(x, 0.3 * std::sin(3.0 * x), 3.0);
    }
    stroke.world.direction = {0.0, 0.0, -1.0};
    return stroke;
}

// Attributes that are affine functions of position are reproduced exactly by
// linear interpolation, so every vertex of every piece must still satisfy them.
Mesh sphereWithAffineAttributes() {
    Mesh sphere = test::makeIcosphere(1.0, 3);
    for (const glm::dvec3& p : sphere.positions) {
        sphere.uvs.emplace_back(static_cast<float>(0.5 + 0.25 * p.x), static_cast<float>(0.5 - 0.25 * p.y));
        sphere.colors.emplace_back(static_cast<float>(0.5 + 0.5 * p.z), 0.25f, 0.75f, 1.0f);
        sphere.normals.push_back(glm::vec3(glm::normalize(p)));
        sphere.tangents.emplace_back(1.0f, 0.0f, 0.0f, -1.0f);
    }
    return sphere;
}

TEST(CutAttributes, EveryNewVertexGetsInterpolatedAttributes) {
    const Mesh sphere = sphereWithAffineAttributes();
    const CutResult result = cutMesh(sphere, wavyWorldStroke(), test::openCut());
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    ASSERT_EQ(result.pieces.size(), 2u);
    std::size_t vertices = 0;
    for (const Piece& piece : result.pieces) {
        const Mesh& m = piece.mesh;
        ASSERT_EQ(m.uvs.size(), m.positions.size());
        ASSERT_EQ(m.colors.size(), m.positions.size());
        ASSERT_EQ(m.normals.size(), m.positions.size());
        ASSERT_EQ(m.tangents.size(), m.positions.size());
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            const glm::dvec3& p = m.positions[v];
            EXPECT_NEAR(m.uvs[v].x, 0.5 + 0.25 * p.x, 1e-6);
            EXPECT_NEAR(m.uvs[v].y, 0.5 - 0.25 * p.y, 1e-6);
            EXPECT_NEAR(m.colors[v].r, 0.5 + 0.5 * p.z, 1e-6);
            EXPECT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-6f) << "normals are renormalised";
            EXPECT_GT(glm::dot(glm::dvec3(m.normals[v]), glm::normalize(p)), 0.99);
            EXPECT_FLOAT_EQ(m.tangents[v].w, -1.0f) << "handedness is kept";
        }
        vertices += m.positions.size();
    }
    EXPECT_GT(vertices, sphere.positions.size()) << "the cut made new vertices";
}

TEST(CutAttributes, MaterialSlotsFollowTheirTriangles) {
    Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2);
    box.materials.assign(box.triangleCount(), MaterialSlot::Surface);
    for (std::size_t t = 0; t < box.triangleCount(); t += 2) box.materials[t] = MaterialSlot::Interior;
    const CutResult result = cutMesh(box, wavyWorldStroke(), test::openCut());
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    double interiorArea = 0.0;
    for (const Piece& piece : result.pieces) {
        ASSERT_EQ(piece.mesh.materials.size(), piece.mesh.triangleCount());
        for (std::size_t t = 0; t < piece.mesh.triangleCount(); ++t) {
            if (piece.mesh.materials[t] == MaterialSlot::Interior) interiorArea += triangleArea(piece.mesh, t);
        }
    }
    double expected = 0.0;
    for (std::size_t t = 0; t < box.triangleCount(); t += 2) expected += triangleArea(box, t);
    EXPECT_NEAR(interiorArea, expected, 1e-12);
}

TEST(CutAttributes, TheInputMeshIsNeverModified) {
    const Mesh sphere = sphereWithAffineAttributes();
    const Mesh copy = sphere;
    const CutResult result = cutMesh(sphere, wavyWorldStroke(), test::openCut());
    ASSERT_EQ(result.status, CutStatus::Cut);
    EXPECT_EQ(sphere.positions, copy.positions);
    EXPECT_EQ(sphere.indices, copy.indices);
    EXPECT_EQ(sphere.uvs, copy.uvs);
}

}  // namespace
}  // namespace freecut
