// Named regression tests: each bug or hard case found, with its input file.

#include <gtest/gtest.h>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/io/mesh_io.h"
#include "freecut/io/stroke_io.h"
#include "primitives.h"
#include "test_support.h"

namespace freecut {
namespace {

Stroke strokeFrom(const std::string& file) {
    const io::StrokeFileResult read = io::readStrokeFile(test::testDataPath("regressions/" + file).string());
    EXPECT_TRUE(read.ok) << read.error;
    return read.ok ? read.strokes.front() : Stroke{};
}

// A zigzag over the 12-triangle crate: three consecutive loop points on one
// face made the same triangle on the piece and on the cap, a zero-thickness
// pocket that left an edge with four triangles. The pair now cancels.
TEST(Regression, CrateZigzagCoincidentCapTriangleCancels) {
    const Mesh crate = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("crate_zigzag_coincident_cap_triangle.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(crate, surface.surface);
    test::expectValidSolidCut(crate, surface.surface, result, "crate zigzag");
}

// camel.off's legs intersect each other (checked triangle against triangle).
// A perspective stroke through that place makes two cut loops that cross in
// the surface's domain: no cap exists, so the cut must refuse with a status
// and leave nothing half-made, while the split alone stays valid.
TEST(Regression, CamelSelfIntersectingLegsGiveCapFailureNotGarbage) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const io::LoadResult camel = io::readMeshFile(test::sharedMesh("camel.off").string());
    ASSERT_TRUE(camel.ok) << camel.error;
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("camel_self_intersecting_legs.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult capped = cutMesh(camel.mesh, surface.surface);
    EXPECT_EQ(capped.status, CutStatus::CapFailure) << capped.message;
    EXPECT_TRUE(capped.pieces.empty());
    const CutResult open = cutMesh(camel.mesh, surface.surface, test::openCut());
    test::expectValidOpenCut(camel.mesh, surface.surface, open, "camel open");
}

// A world stroke grazing the Duck where the view ray runs along its surface:
// the loop folds over in (u, v) and its straight pieces crossed there, so the
// cap could not be triangulated. The fold is now untangled in the domain
// (3D positions untouched).
TEST(Regression, DuckGrazingCutFoldsInTheDomainAndStillCaps) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const io::LoadResult duck = io::readMeshFile(test::sharedMesh("Duck.glb").string());
    ASSERT_TRUE(duck.ok) << duck.error;
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("duck_grazing_fold.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    test::expectValidSolidCut(duck.mesh, surface.surface, cutMesh(duck.mesh, surface.surface), "duck grazing");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Cutting a piece again from the same view: the first cap lies in a plane
// holding the view direction, so every cap triangle is seen edge-on and the
// second cut runs along generators through it. A vertex event used to be
// counted twice there (an odd-degree path: "ends inside the silhouette").
TEST(Regression, RecuttingACapSeenEdgeOnMakesTheEightPuzzlePieces) {
    const io::LoadResult crate = io::readMeshFile(test::assetPath("crate.glb").string());
    ASSERT_TRUE(crate.ok) << crate.error;
    const io::StrokeFileResult strokes = io::readStrokeFile(test::testDataPath("strokes/puzzle_three_strokes.json").string());
    ASSERT_TRUE(strokes.ok) << strokes.error;
    std::vector<Mesh> pieces{crate.mesh};
    for (const Stroke& stroke : strokes.strokes) {
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        std::vector<Mesh> next;
        for (const Mesh& piece : pieces) {
            const CutResult result = cutMesh(piece, surface.surface);
            test::expectValidSolidCut(piece, surface.surface, result, "puzzle stroke");
            for (const Piece& made : result.pieces) next.push_back(made.mesh);
        }
        pieces = std::move(next);
    }
    ASSERT_EQ(pieces.size(), 8u);
    for (const Mesh& piece : pieces) EXPECT_NEAR(signedVolume(piece), 0.125, 1e-12);
}

}  // namespace
}  // namespace freecut
