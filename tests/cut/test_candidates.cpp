// The candidates found through the mesh's triangle tree are exactly those of
// the test over every triangle, for every kind of surface (cylinder, cone
// from a perspective view, orthographic) and meshes whose triangles are
// very unequal (a UV sphere's poles) or far from the origin.

#include <random>

#include <gtest/gtest.h>

#include "freecut/cut/candidates.h"
#include "freecut/cut/ruled_surface.h"
#include "freecut/cut/split.h"
#include "freecut/cut/validate.h"
#include "primitives.h"
#include "random_strokes.h"

namespace freecut {
namespace {

void expectTreeFindsTheSameCandidates(const Mesh& mesh, const TriangleTree& tree, std::uint64_t seed) {
    const BoundingBox box = boundingBox(mesh);
    std::mt19937_64 rng(seed);
    std::size_t hits = 0;
    for (std::uint64_t i = 0; i < 2 * test::kStrokeShapes * test::kStrokeViews; ++i) {
        const Stroke stroke = test::randomStroke(box, rng, test::cycledSpec(i));
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        const SurfaceImage image(surface.surface);
        const CandidateResult everyTriangle = findCandidates(mesh, image);
        const CandidateResult throughTree = findCandidates(mesh, image, tree);
        hits += everyTriangle.triangles.empty() ? 0 : 1;
        EXPECT_EQ(throughTree.triangles, everyTriangle.triangles) << "stroke " << i;
        // Subtrees shared with the helper thread: the same set, in the same order.
        EXPECT_EQ(findCandidates(mesh, image, tree, true).triangles, everyTriangle.triangles) << "stroke " << i << ", parallel";
    }
    EXPECT_GT(hits, test::kStrokeShapes * test::kStrokeViews);  // most strokes cross the mesh
}

// Both trees: over single triangles, and over the split's patches (as prepareMesh builds it).
void expectTreesFindTheSameCandidates(const Mesh& mesh, std::uint64_t seed) {
    expectTreeFindsTheSameCandidates(mesh, buildTriangleTree(mesh), seed);
    const SplitTopology topology = splitTopology(mesh, weldByPosition(mesh.positions), boundingBox(mesh));
    expectTreeFindsTheSameCandidates(mesh, buildTriangleTree(mesh, topology.patchBegin, topology.patchTriangles), seed);
}

TEST(Candidates, TreeFindsTheSameTrianglesOnAnIcosphere) { expectTreesFindTheSameCandidates(test::makeIcosphere(1.0, 4), 3); }

TEST(Candidates, TreeFindsTheSameTrianglesOnAUvSphereFarFromTheOrigin) {
    expectTreesFindTheSameCandidates(test::makeUVSphere(0.5, 40, 80, glm::dvec3(1e4, -2e4, 3e3)), 5);
}

TEST(Candidates, TreeFindsTheSameTrianglesOnATorus) { expectTreesFindTheSameCandidates(test::makeTorus(1.0, 0.3, 64, 24), 7); }

TEST(Candidates, TreeOfAnEmptyMeshFindsNothing) {
    const Mesh empty;
    const TriangleTree tree = buildTriangleTree(empty);
    EXPECT_TRUE(tree.nodes.empty());
    std::mt19937_64 rng(1);
    const StrokeSurfaceResult surface =
        buildRuledSurface(test::randomStroke(boundingBox(test::makeIcosphere(1.0, 1)), rng, test::cycledSpec(0)));
    EXPECT_TRUE(findCandidates(empty, SurfaceImage(surface.surface), tree).triangles.empty());
}

}  // namespace
}  // namespace freecut
