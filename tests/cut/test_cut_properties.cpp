// Seeded random strokes over procedural meshes: every cut keeps the invariants.

#include <random>

#include <gtest/gtest.h>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "primitives.h"
#include "random_strokes.h"

namespace freecut {
namespace {

struct NamedMesh {
    const char* name;
    Mesh mesh;
};

std::vector<NamedMesh> proceduralMeshes() {
    return {{"box-1", test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1)},
            {"box-6", test::makeBox(glm::dvec3(-1.0, -0.5, -2.0), glm::dvec3(1.0, 0.5, 2.0), 6)},
            {"icosphere-3", test::makeIcosphere(1.0, 3)},
            {"uvsphere", test::makeUVSphere(1.0, 16, 24)},
            {"torus", test::makeTorus(2.0, 0.6, 40, 20)}};
}

void cutRandomly(const NamedMesh& named, test::StrokeView view, int strokes, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const BoundingBox box = boundingBox(named.mesh);
    int cuts = 0;
    for (int i = 0; i < strokes; ++i) {
        const test::RandomStrokeSpec spec{static_cast<test::StrokeShape>(i % 3), view};
        const Stroke stroke = test::randomStroke(box, rng, spec);
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        const CutResult result = cutMesh(named.mesh, surface.surface, test::openCut());
        const std::string label = std::string(named.name) + " seed " + std::to_string(seed) + " stroke " + std::to_string(i);
        ASSERT_TRUE(result.status == CutStatus::Cut || result.status == CutStatus::MissesMesh)
            << label << ": " << toString(result.status) << " " << result.message;
        if (result.status != CutStatus::Cut) continue;
        ++cuts;
        test::expectValidOpenCut(named.mesh, surface.surface, result, label);
        test::expectValidSolidCut(named.mesh, surface.surface, cutMesh(named.mesh, surface.surface), label + " (capped)");
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(cuts, strokes / 3) << "most strokes through the middle must cut";
}

TEST(CutProperties, WorldStrokesOnProceduralMeshes) {
    for (const NamedMesh& m : proceduralMeshes()) cutRandomly(m, test::StrokeView::World, 60, 1);
}
TEST(CutProperties, PerspectiveStrokesOnProceduralMeshes) {
    for (const NamedMesh& m : proceduralMeshes()) cutRandomly(m, test::StrokeView::Perspective, 60, 2);
}
TEST(CutProperties, OrthographicStrokesOnProceduralMeshes) {
    for (const NamedMesh& m : proceduralMeshes()) cutRandomly(m, test::StrokeView::Orthographic, 60, 3);
}

}  // namespace
}  // namespace freecut
