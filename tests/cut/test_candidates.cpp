// The candidates found through the mesh's triangle tree are exactly those of
// the test over every triangle, for every kind of surface (cylinder, cone
// from a perspective view, orthographic) and meshes whose triangles are
// very unequal (a UV sphere's poles) or far from the origin.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "freecut/cut/candidates.h"
#include "freecut/cut/intersect.h"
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

TEST(Candidates, TreeOverOneGroupOfEveryTriangleFindsTheSameTriangles) {
    // One group larger than a leaf may hold: it is cut into leaves of TriangleTree::kMaxLeafTriangles.
    const Mesh mesh = test::makeTorus(1.0, 0.3, 32, 12);
    std::vector<std::uint32_t> begin{0, static_cast<std::uint32_t>(mesh.triangleCount())}, every(mesh.triangleCount());
    for (std::uint32_t t = 0; t < every.size(); ++t) every[t] = t;
    expectTreeFindsTheSameCandidates(mesh, buildTriangleTree(mesh, begin, every), 11);
}

// The spans the image gives an edge hold every crossing on the edge: the
// same hits as a solve over all the spans, for curves of a few spans (the
// image's grid), of hundreds (a coarser grid) and of more (its tree alone).
TEST(Candidates, SpansOverlappingAnEdgeHoldEveryCrossingOnIt) {
    const Mesh mesh = test::makeIcosphere(1.0, 3);
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    std::size_t crossings = 0;
    for (const int controlCount : {8, 100, 200}) {
        std::vector<glm::dvec3> control;
        for (int i = 0; i < controlCount; ++i) {
            const double x = -1.2 + 2.4 * i / (controlCount - 1);
            control.emplace_back(x, 0.5 * std::sin(9.0 * x) + jitter(rng), 2.0);
        }
        for (const bool cone : {false, true}) {
            const BSpline curve = makeUniformBSpline(control, 3);
            const RuledSurface surface = cone ? makeCone(curve, glm::dvec3(0.1, 0.2, 5.0))
                                              : makeCylinder(curve, glm::normalize(glm::dvec3(0.1, -0.2, -1.0)));
            const SurfaceImage image(surface);
            std::vector<std::uint32_t> spans;
            std::vector<LineHit> restricted;
            for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                for (int k = 0; k < 3; ++k) {
                    const glm::dvec3& p = mesh.positions[mesh.indices[3 * t + k]];
                    const glm::dvec3& q = mesh.positions[mesh.indices[3 * t + (k + 1) % 3]];
                    glm::dvec2 ip, iq;
                    ASSERT_TRUE(image.project(p, ip) && image.project(q, iq));
                    ImageBox box;
                    box.expand(ip);
                    box.expand(iq);
                    spans.clear();
                    image.spansOverlapping(box, spans);
                    EXPECT_TRUE(std::is_sorted(spans.begin(), spans.end()));
                    EXPECT_EQ(std::adjacent_find(spans.begin(), spans.end()), spans.end());
                    restricted.clear();
                    intersectLineSpans(surface, p, q - p, spans, restricted);
                    std::vector<double> expected, found;
                    for (const LineHit& hit : intersectLine(surface, p, q - p)) {
                        if (hit.t >= 0.0 && hit.t <= 1.0) expected.push_back(hit.u);
                    }
                    for (const LineHit& hit : restricted) {
                        if (hit.t >= 0.0 && hit.t <= 1.0) found.push_back(hit.u);
                    }
                    EXPECT_EQ(found, expected) << controlCount << " control points, triangle " << t << ", edge " << k;
                    crossings += expected.size();
                }
            }
        }
    }
    EXPECT_GT(crossings, 1000u);  // the curves do cross the sphere
}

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
