// The validators on meshes whose answers are known by construction.

#include <cmath>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/validate.h"
#include "primitives.h"

namespace freecut {
namespace {

TEST(Validate, UnitCubeIsAClosedOrientedGenusZeroSolid) {
    const Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 3);
    const MeshReport r = analyzeMesh(cube);
    EXPECT_TRUE(r.closed);
    EXPECT_TRUE(r.manifold);
    EXPECT_TRUE(r.oriented);
    EXPECT_TRUE(isValidSolid(r));
    EXPECT_NEAR(r.volume, 1.0, 1e-14);
    EXPECT_NEAR(r.area, 6.0, 1e-13);
    EXPECT_EQ(r.eulerCharacteristic, 2);
    EXPECT_EQ(r.genus, 0);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.triangles, 6u * 9u * 2u);
    EXPECT_EQ(r.vertices, 8u + 12u * 2u + 6u * 4u);
    EXPECT_NEAR(volumeCentroid(cube).x, 0.5, 1e-14);
}

TEST(Validate, TorusHasGenusOne) {
    const MeshReport r = analyzeMesh(test::makeTorus(2.0, 0.5, 24, 12));
    EXPECT_TRUE(isValidSolid(r));
    EXPECT_EQ(r.genus, 1);
    EXPECT_EQ(r.eulerCharacteristic, 0);
}

TEST(Validate, InvertedOrientationGivesNegativeVolumeButStaysOriented) {
    Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(2.0), 1);
    for (std::size_t t = 0; t < cube.triangleCount(); ++t) std::swap(cube.indices[3 * t + 1], cube.indices[3 * t + 2]);
    const MeshReport r = analyzeMesh(cube);
    EXPECT_TRUE(r.oriented);
    EXPECT_NEAR(r.volume, -8.0, 1e-13);
    EXPECT_FALSE(isValidSolid(r));
}

TEST(Validate, OneFlippedTriangleIsMisoriented) {
    Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    std::swap(cube.indices[1], cube.indices[2]);
    const MeshReport r = analyzeMesh(cube);
    EXPECT_TRUE(r.closed);
    EXPECT_FALSE(r.oriented);
    EXPECT_EQ(r.misorientedEdges, 3u);
}

TEST(Validate, RemovedTriangleOpensThreeBoundaryEdges) {
    Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    cube.indices.resize(cube.indices.size() - 3);
    const MeshReport r = analyzeMesh(cube);
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r.boundaryEdges, 3u);
    EXPECT_TRUE(r.manifold);
}

TEST(Validate, DoubledFaceMakesANonManifoldEdge) {
    // As in dragon-100k.ply: one triangle twice, with opposite orientation.
    Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    cube.indices.insert(cube.indices.end(), {cube.indices[0], cube.indices[2], cube.indices[1]});
    cube.indices.insert(cube.indices.end(), {cube.indices[0], cube.indices[1], cube.indices[2]});
    const MeshReport r = analyzeMesh(cube);
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.manifold);
    EXPECT_EQ(r.nonManifoldEdges, 3u);
}

TEST(Validate, SplitSeamVerticesWeldClosed) {
    // The same cube with every triangle owning its own three vertices (a glTF
    // mesh split at every seam): welded by position it is still closed.
    const Mesh shared = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 2);
    Mesh soup;
    for (std::uint32_t index : shared.indices) {
        soup.positions.push_back(shared.positions[index]);
        soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size() - 1));
    }
    const MeshReport r = analyzeMesh(soup);
    EXPECT_TRUE(isValidSolid(r));
    EXPECT_EQ(r.vertices, analyzeMesh(shared).vertices);
    EXPECT_EQ(r.storedVertices, soup.positions.size());
}

// prepareMesh's closedness test (each welded edge once in each direction)
// on the meshes above whose answer is known, seams split and welded included.
TEST(Validate, ClosedOrientedEdgesHoldOnlyForAClosedConsistentlyWoundMesh) {
    const Mesh cube = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 2);
    // prepareMesh reads the same answer off its split topology.
    auto closedOriented = [](const Mesh& mesh) {
        const bool closed = hasClosedOrientedEdges(mesh, weldByPosition(mesh.positions));
        EXPECT_EQ(prepareMesh(mesh).closed, closed);
        return closed;
    };
    EXPECT_TRUE(closedOriented(cube));
    Mesh inverted = cube;
    for (std::size_t t = 0; t < inverted.triangleCount(); ++t) std::swap(inverted.indices[3 * t + 1], inverted.indices[3 * t + 2]);
    EXPECT_TRUE(closedOriented(inverted)) << "inside out is still consistently wound (the volume tells)";
    Mesh flipped = cube;
    std::swap(flipped.indices[1], flipped.indices[2]);
    EXPECT_FALSE(closedOriented(flipped)) << "one flipped triangle uses its edges twice in one direction";
    Mesh open = cube;
    open.indices.resize(open.indices.size() - 3);
    EXPECT_FALSE(closedOriented(open));
    Mesh doubled = cube;
    doubled.indices.insert(doubled.indices.end(), {cube.indices[0], cube.indices[2], cube.indices[1]});
    doubled.indices.insert(doubled.indices.end(), {cube.indices[0], cube.indices[1], cube.indices[2]});
    EXPECT_FALSE(closedOriented(doubled));
    Mesh collapsed = cube;
    collapsed.indices[1] = collapsed.indices[0];
    EXPECT_FALSE(closedOriented(collapsed));
    Mesh soup;
    for (std::uint32_t index : cube.indices) {
        soup.positions.push_back(cube.positions[index]);
        soup.indices.push_back(static_cast<std::uint32_t>(soup.positions.size() - 1));
    }
    EXPECT_TRUE(closedOriented(soup));
    EXPECT_FALSE(closedOriented(Mesh{}));
    Mesh twins;  // one triangle twice: the same way round, then opposite (a closed flat double layer)
    twins.positions = {glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0)};
    twins.indices = {0, 1, 2, 0, 1, 2};
    EXPECT_FALSE(closedOriented(twins));
    twins.indices = {0, 1, 2, 0, 2, 1};
    EXPECT_TRUE(closedOriented(twins));
}

TEST(Validate, TwoSeparateCubesAreTwoComponents) {
    Mesh two = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    appendMesh(two, test::makeBox(glm::dvec3(3.0), glm::dvec3(4.0), 1));
    const MeshReport r = analyzeMesh(two);
    EXPECT_EQ(r.components, 2u);
    EXPECT_NEAR(r.volume, 2.0, 1e-13);
    EXPECT_EQ(r.genus, 0);
}

TEST(Validate, BowtieVertexIsNonManifold) {
    // Two tetrahedra sharing one vertex only.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 5, 4, 0, 4, 6, 0, 6, 5, 4, 5, 6};
    const MeshReport r = analyzeMesh(m);
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.nonManifoldVertices, 1u);
    EXPECT_FALSE(r.manifold);
}

TEST(Validate, ZeroAreaTriangleIsDegenerate) {
    Mesh m = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    m.positions.push_back({0.5, 0.5, 0.5});
    m.positions.push_back({0.6, 0.6, 0.6});
    m.positions.push_back({0.7, 0.7, 0.7});
    const std::uint32_t n = static_cast<std::uint32_t>(m.positions.size());
    m.indices.insert(m.indices.end(), {n - 3, n - 2, n - 1});
    EXPECT_EQ(degenerateTriangleCount(m, degenerateAreaThreshold(boundingBox(m))), 1u);
}

TEST(Validate, EmptyMeshReportsNothingAndIsNoSolid) {
    const MeshReport r = analyzeMesh(Mesh{});
    EXPECT_EQ(r.triangles, 0u);
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.bbox.valid);
    EXPECT_FALSE(isValidSolid(r));
}

TEST(Validate, MeshDataErrorsAreNamed) {
    Mesh m = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    m.indices.push_back(0);
    EXPECT_EQ(checkMeshData(m), MeshDataError::IndexCountNotMultipleOfThree);
    m.indices.push_back(1);
    m.indices.push_back(999);
    EXPECT_EQ(checkMeshData(m), MeshDataError::IndexOutOfRange);
    m.indices.resize(m.indices.size() - 3);
    m.positions[0].x = std::nan("");
    EXPECT_EQ(checkMeshData(m), MeshDataError::NonFinitePosition);
    m.positions[0].x = 0.0;
    m.normals.resize(3);
    EXPECT_EQ(checkMeshData(m), MeshDataError::AttributeSizeMismatch);
}

TEST(Validate, WeldingTreatsNegativeZeroAsZero) {
    const Welding w = weldByPosition({{0.0, 1.0, 2.0}, {-0.0, 1.0, 2.0}, {1.0, 1.0, 2.0}});
    EXPECT_EQ(w.weldedCount, 2u);
    EXPECT_EQ(w.canonical[0], w.canonical[1]);
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

std::vector<std::uint32_t> allTriangles(const Mesh& mesh) {
    std::vector<std::uint32_t> all(mesh.triangleCount());
    for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
    return all;
}

TEST(Validate, SeamCheckFindsNoOverusedEdgeOnAClosedSolid) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2);
    EXPECT_EQ(countOverusedEdges(box, allTriangles(box)), 0u);
    EXPECT_EQ(countOverusedEdges(box, {}), 0u) << "an empty seam";
}

TEST(Validate, SeamCheckFindsAFoldedPairOnAnEdge) {
    // A second copy of two adjacent triangles, welded by position to the
    // first: their shared edge and their outer edges are used twice in one direction.
    Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    const std::size_t triangles = box.triangleCount();
    for (std::size_t t = 0; t < 2; ++t) {
        for (int k = 0; k < 3; ++k) {
            box.positions.push_back(box.positions[box.indices[3 * t + k]]);
            box.indices.push_back(static_cast<std::uint32_t>(box.positions.size() - 1));
        }
    }
    EXPECT_GT(countOverusedEdges(box, allTriangles(box)), 0u);
    std::vector<std::uint32_t> copies{static_cast<std::uint32_t>(triangles), static_cast<std::uint32_t>(triangles + 1)};
    EXPECT_EQ(countOverusedEdges(box, copies), 0u) << "alone, the copies are a plain open patch";
}

TEST(Validate, SeamCheckCountsACollapsedEdge) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    mesh.indices = {0, 1, 2};
    EXPECT_EQ(countOverusedEdges(mesh, {0}), 1u);
}

// Two boxes touching at one corner, (1, 1, 1): every edge has two triangles,
// yet the corner is not a 2-manifold vertex (two closed fans meet there).
TEST(Validate, SeamCheckFindsAPointWhereTwoFansTouch) {
    Mesh two = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 1);
    appendMesh(two, test::makeBox(glm::dvec3(1.0), glm::dvec3(2.0), 1));
    const SeamReport both = checkSeam(two, allTriangles(two));
    EXPECT_EQ(both.overusedEdges, 0u);
    EXPECT_EQ(both.pinchedVertices, 1u);
    EXPECT_FALSE(both.clean());
    EXPECT_EQ(analyzeMesh(two).nonManifoldVertices, 1u) << "the full validator agrees";
    const Mesh one = test::makeBox(glm::dvec3(0.0), glm::dvec3(1.0), 3);
    EXPECT_TRUE(checkSeam(one, allTriangles(one)).clean());
    // Only part of a fan listed: that point is not judged.
    EXPECT_EQ(checkSeam(two, {0, 1, 2}).pinchedVertices, 0u);
}

}  // namespace
}  // namespace freecut
