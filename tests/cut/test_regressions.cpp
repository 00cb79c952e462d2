// Named regression tests: each bug or hard case found, with its input file.

#include <utility>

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
    const io::StrokeFileResult strokes =
        io::readStrokeFile(test::testDataPath("strokes/puzzle_three_strokes.json").string());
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

namespace freecut {
namespace {

// Found by the property test at scale (test_cut_at_scale.cpp, issue 9) and
// by tools/soak; the stroke files replay them bit for bit. Each was refused
// (GeometryFailure, CapFailure or a false EndsInsideMesh) until its fix.
void expectSolidCutOfFile(const Mesh& mesh, const std::string& strokeFile, const std::string& label) {
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom(strokeFile));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    test::expectValidSolidCut(mesh, surface.surface, cutMesh(mesh, surface.surface), label);
}

Mesh loadedMesh(const std::filesystem::path& path) {
    const io::LoadResult loaded = io::readMeshFile(path.string());
    EXPECT_TRUE(loaded.ok) << loaded.error;
    return loaded.mesh;
}

// An orthographic zigzag over crate.glb runs along a face: the cap and the
// piece triangulated the same polygon of loop points in the face's plane
// with other diagonals (an edge with four triangles). The cap's triangles in
// the face's plane are now subtracted from the face (merge.h).
TEST(Regression, CrateOrthographicZigzagAlongAFaceSubtractsTheCapFromTheFace) {
    expectSolidCutOfFile(loadedMesh(test::assetPath("crate.glb")),
                         "crate_seed_17583200972833127_non_manifold_edge.json", "crate seed 17583200972833127");
}

// Found by tools/soak (mesh box-1, seed 9835): a perspective wavy stroke
// along the 12-triangle unit box's top face; loop points 8-35 all lie on
// z = 1 and the piece's fan and the cap's triangles of them overlapped there
// (the smallest input of the crate failure above).
TEST(Regression, TwelveTriangleBoxWavyCutAlongAFaceSubtractsTheCapFromTheFace) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    expectSolidCutOfFile(box, "box1_seed_9835_non_manifold_edge.json", "box-1 seed 9835");
}

// A cut of plank.glb shaves off a flat sliver: one piece triangle and one
// cap triangle on the same three loop points, which cancel, leaving a piece
// with no triangles. Such a piece is dropped (merge.cpp).
TEST(Regression, PlankCutDropsTheFlatSliverItShaves) {
    expectSolidCutOfFile(loadedMesh(test::assetPath("plank.glb")), "plank_seed_45272326849168019_empty_piece.json",
                         "plank seed 45272326849168019");
}

// A stroke whose ends are far outside rock.glb's silhouette was reported as
// ending inside it: the surface crosses one mesh edge twice, both triangles
// of the edge had a straight chord between the two crossings, and one of
// the two was dropped as a repeat (an odd-degree path). Both are dropped now
// (cut_paths.cpp): the two-node loop they make encloses nothing.
TEST(Regression, RockEdgeCrossedTwiceIsNoFalseEndsInsideMesh) {
    expectSolidCutOfFile(loadedMesh(test::assetPath("rock.glb")), "rock_seed_55319810132672519_false_ends_inside.json",
                         "rock seed 55319810132672519");
}

// A cut of the 20 mm calibration cube's lettering: the surface crosses a
// lettering edge twice and the two straight chords there made a loop of two
// points, whose two segments overlap in (u, v): the cap could not be
// triangulated. Such a loop encloses nothing and is dropped (cut_paths.cpp).
TEST(Regression, CalibrationCubeEdgeCrossedTwiceMakesNoTwoPointLoop) {
    FREECUT_REQUIRE_SHARED_MESHES();
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl")),
                         "xyz_cube_seed_40762091497324929_cap_crossing.json", "xyz cube seed 40762091497324929");
}

// A cut of the calibration cube made a closed piece of zero volume (a flat
// sliver whose faces and cap cancel): it is dropped now, the cut is valid.
TEST(Regression, CalibrationCubeCutMakesNoZeroVolumePiece) {
    FREECUT_REQUIRE_SHARED_MESHES();
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl")),
                         "xyz_cube_seed_40762091497325079_zero_volume_piece.json", "xyz cube seed 40762091497325079");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (mesh box-1, seed 73327): a piece came back with a
// non-manifold vertex, a loop point where two closed fans of the piece
// touch, which the seam's edge check could not see. The seam check now
// counts such pinched loop points (merge.h) and the cut is redone.
TEST(Regression, TwelveTriangleBoxCutIsNotPinchedAtALoopPoint) {
    expectSolidCutOfFile(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1), "box1_seed_73327_pinched_vertex.json",
                         "box-1 seed 73327");
}

// Found by tools/soak (rock.glb, seed 5035): a second edge crossed twice
// (see RockEdgeCrossedTwiceIsNoFalseEndsInsideMesh), there a CapFailure.
TEST(Regression, RockEdgeCrossedTwiceMakesNoTwoPointLoop) {
    expectSolidCutOfFile(loadedMesh(test::assetPath("rock.glb")), "rock_seed_5035_edge_crossed_twice.json",
                         "rock seed 5035");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// A face in a plane through the eye (the box's x = 0 face, eye at x = 0) is
// seen edge-on: the generator crossing it lies in its plane, where the "in
// front of the eye" test divided 0 by a rounding-sized number and said no
// for one of the face's two triangles (an odd path: EndsInsideMesh). The
// tie-break for such a triangle is in cut_paths.h.
TEST(Regression, FaceSeenEdgeOnThroughTheEyeIsNoFalseEndsInsideMesh) {
    const Mesh box = test::makeBox({0.0, 1.2, -0.4}, {0.5, 1.8, 0.4}, 1);
    expectSolidCutOfFile(box, "edge_on_face_through_the_eye.json", "edge-on face");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (uvsphere, seed 67511): the cut takes off a real chip
// about 2e-5 of the diagonal across (volume 1.8e-13), which the seam check
// took for a zero-thickness double layer by its volume alone (below 1e-14 of
// the diagonal cubed) and refused. A double layer is told by its volume
// against its area now (cut.cpp), and the chip is a piece.
TEST(Regression, UVSphereSmallChipIsAPiece) {
    const Mesh sphere = test::makeUVSphere(1.0, 16, 24);
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("uvsphere_seed_67511_small_chip.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(sphere, surface.surface);
    test::expectValidSolidCut(sphere, surface.surface, result, "uvsphere seed 67511");
    EXPECT_EQ(result.pieces.size(), 3u);
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (calibration cube, seed 65153): the loop leaves a mesh
// edge and comes back to it, and the cap joined the two loop points on that
// edge with an edge of its own, hinging on the mesh edge (four triangles
// there); the flip that avoids such edges needs a convex quadrilateral and
// had none. Such a cap edge now gets a Steiner point at its middle (caps.cpp).
TEST(Regression, CalibrationCubeCapEdgeOnAMeshEdgeIsSplit) {
    FREECUT_REQUIRE_SHARED_MESHES();
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl")),
                         "xyz_cube_seed_65153_cap_edge_on_a_mesh_edge.json", "xyz cube seed 65153");
}

// Found by tools/soak (bob-small, seed 128346): the same cap edge between two
// loop points made the piece touch itself at a loop point (two closed fans,
// refused by the seam check); the Steiner point removes it.
TEST(Regression, BobCapEdgeThatPinchedALoopPointIsSplit) {
    FREECUT_REQUIRE_SHARED_MESHES();
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("bob-small.ply")), "bob_seed_128346_pinched_loop_point.json",
                         "bob seed 128346");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (capsule.glb, seed 6004937): the cut passes 1e-8 from
// the capsule's pole, just beyond the snap distance, so the loop turns
// around it through 14 points within 7e-7 of it. The cap's triangulation had
// only those loop points there and joined them to each other: 5 triangles
// of three nearly collinear loop points per piece, below the degenerate
// area. Such a triangle now gets a Steiner point at its circumcentre
// (CapOptions::degenerateArea, caps.cpp).
TEST(Regression, CapsuleCutPastThePoleMakesNoDegenerateCapTriangles) {
    const Mesh capsule = loadedMesh(test::assetPath("capsule.glb"));
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("capsule_seed_6004937_degenerate_cap_triangles.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(capsule, surface.surface);
    test::expectValidSolidCut(capsule, surface.surface, result, "capsule seed 6004937");
    EXPECT_EQ(result.pieces.size(), 2u);
    EXPECT_EQ(result.stats.degenerateFaces, 0u);
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (bob-small, seeds 6034803 and 6190970): the surface
// crosses one mesh edge twice; in one of the edge's triangles (seen nearly
// edge-on) the cut follows the curve through interior points, in the other
// it is the straight chord between the two crossings, which runs along the
// edge. That loop of 3 or 4 points lies in the first triangle's plane, so
// every cosine of its inside test was rounding (+2e-17, +1.8e-14 summed)
// and the caps refused with "inside disagrees". Such a flat loop has no
// vote now (kFlatLoopCosine, caps.cpp): its cap is flat in the face and the
// merge cancels it against the lens it bounds. The two older refusals of
// the same kind (bob-small 386405: a 3-point lens, +2.7e-16; calibration
// cube 514017: a 6-point lens, +2.1e-14) cut for the same reason.
TEST(Regression, EdgeCrossedTwiceWithOneCurvedChordIsNoInsideMismatch) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const Mesh bob = loadedMesh(test::sharedMesh("bob-small.ply"));
    const Mesh cube = loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl"));
    const std::pair<const Mesh*, const char*> cases[] = {
        {&bob, "bob_small_seed_6034803_cap_inside_mismatch.json"},
        {&bob, "bob_small_seed_6190970_cap_inside_mismatch.json"},
        {&bob, "bob_small_seed_386405_cap_inside_mismatch.json"},
        {&cube, "xyz_cube_seed_514017_cap_inside_mismatch.json"},
    };
    for (const auto& [mesh, file] : cases) {
        const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom(file));
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        const CutResult result = cutMesh(*mesh, surface.surface);
        test::expectValidSolidCut(*mesh, surface.surface, result, file);
        EXPECT_EQ(result.stats.degenerateFaces, 0u) << file;
        double cancelled = 0.0;
        for (const Piece& piece : result.pieces) cancelled += piece.cancelledArea;
        EXPECT_GT(cancelled, 0.0) << file << ": the lens and its flat cap cancel";
    }
}

// Found by tools/soak (calibration cube, seed 12120373): a letter's wall,
// nearly parallel to the view, crossed twice along its foot (the edge where
// it meets the top face). In the wall's triangle the cut curves up through
// an interior point; in the top face's it stays straight along the edge,
// so the small loop of 3 points bounds a sliver of the wall, and the split
// gave the straight segment that sliver's normal (the wall's) instead of
// the top face's. Its one wrong vote outweighed the two right ones (+0.355
// against -0.195 and -0.146) and the caps refused with "inside disagrees".
// Such a segment has no normal now (split.cpp, crossesOneEdgeTwice).
TEST(Regression, EdgeCrossedTwiceAtAWallsFootIsNoInsideMismatch) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const Mesh cube = loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl"));
    const char* file = "xyz_cube_seed_12120373_edge_crossed_twice_at_a_walls_foot.json";
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom(file));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(cube, surface.surface);
    ASSERT_EQ(result.status, CutStatus::Cut) << result.message;
    test::expectValidSolidCut(cube, surface.surface, result, file);
    EXPECT_EQ(result.pieces.size(), 2u);
    EXPECT_EQ(result.loops.size(), 2u) << "the section and the small loop at the wall's foot";
    EXPECT_EQ(result.stats.degenerateFaces, 0u);
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (crate.glb seeds 580111 and 7287315, calibration cube
// seed 334323; all GeometryFailure): the loop runs along a mesh face and
// leaves it by a little (1e-3 of the diagonal on crate 7287315), so its
// region in Ω is too narrow for any grid point at any level, and the cap of
// loop points alone lay flat on that face: an edge with four triangles, or
// after the coplanar subtraction a pinched loop point, on every grid. On the
// retries a cap triangle of three loop points farther than the chord
// tolerance from the surface now gets a Steiner point on the surface
// (CapOptions::flatTolerance, caps.cpp), and the cap leaves the face.
TEST(Regression, CapOfLoopPointsAlongAFaceGetsSteinerPointsOnTheSurface) {
    const Mesh crate = loadedMesh(test::assetPath("crate.glb"));
    expectSolidCutOfFile(crate, "crate_seed_7287315_geometry_failure.json", "crate seed 7287315");
    expectSolidCutOfFile(crate, "crate_seed_580111_geometry_failure.json", "crate seed 580111");
    if (!test::sharedMeshesAvailable()) GTEST_SKIP() << "../shared/meshes is absent";
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl")),
                         "xyz_cube_seed_334323_geometry_failure.json", "xyz cube seed 334323");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (calibration cube seed 7250107, plank seed 8037099,
// capsule.glb seed 9091002: SelfIntersectingStroke; box-1 seed 508023:
// CapFailure, a cap region with no piece, the loop being inside one
// triangle, see below): the stroke's 32
// points do not cross themselves seen along the sweep, but the
// least-squares cubic fitted to them did, a small loop or fold just after a
// sharp corner (the cube's at u 0.363-0.373, after a 111-degree corner), so
// three sheets of the ruled surface crossed one triangle. The fit is now
// split at the corner nearest such a crossing and each stretch fitted alone
// (stroke_fit.cpp), and the curves cross nowhere the points do not.
TEST(Regression, FittedLoopAtASharpCornerIsBrokenAtTheCorner) {
    expectSolidCutOfFile(loadedMesh(test::assetPath("plank.glb")), "plank_seed_8037099_self_crossing_stroke.json",
                         "plank seed 8037099");
    expectSolidCutOfFile(loadedMesh(test::assetPath("capsule.glb")), "capsule_seed_9091002_fitted_loop.json",
                         "capsule seed 9091002");
    expectSolidCutOfFile(test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1),
                         "box1_seed_508023_cap_region_without_piece.json", "box-1 seed 508023");
    if (!test::sharedMeshesAvailable()) GTEST_SKIP() << "../shared/meshes is absent";
    expectSolidCutOfFile(loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl")),
                         "xyz_cube_seed_7250107_chords_cross.json", "xyz cube seed 7250107");
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// A world stroke over the 12-triangle box whose points do loop, inside one
// triangle of the top face (and of the bottom one): the cut path in that
// triangle crosses itself. The split compared only different chords, so the
// face walk found a region bounded by that chord on both sides and the caps
// a region with no piece (CapFailure, as box-1 seed 508023 before its fit
// was mended). A chord crossing itself is a self-crossing stroke over the
// mesh now, refused as the policy says.
TEST(Regression, StrokeLoopingInsideOneTriangleIsSelfIntersectingStroke) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("box1_loop_inside_one_triangle.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(box, surface.surface);
    EXPECT_EQ(result.status, CutStatus::SelfIntersectingStroke) << result.message;
    EXPECT_TRUE(result.pieces.empty());
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// Found by tools/soak (calibration cube, seed 396770; CapFailure): the cut
// makes two loops, one in the plane of a face of the cube (x = -47.95) and
// one over the lettering on it, 0.006 away, which the first follows for a
// while. The second's chord between its points 17 and 18 is 2 units of v
// long and sags 5e-5 in u past the first loop's point 53 (point 30 of loop
// 1), so the loops' polylines crossed in Ω where the curves do not, and the
// cap could not be triangulated. Such a point's domain position is now
// reflected across the chord to its neighbours' side (caps.cpp; its 3D
// position stays the loop point).
TEST(Regression, CalibrationCubeLoopsCrossingInTheDomainAreSeparated) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const Mesh cube = loadedMesh(test::sharedMesh("xyz-calibration-cube-20mm.stl"));
    const StrokeSurfaceResult surface = buildRuledSurface(strokeFrom("xyz_cube_seed_396770_cap_failure.json"));
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const CutResult result = cutMesh(cube, surface.surface);
    test::expectValidSolidCut(cube, surface.surface, result, "xyz cube seed 396770");
    EXPECT_EQ(result.stats.loops, 2u);
    EXPECT_EQ(result.stats.degenerateFaces, 0u);
}

}  // namespace
}  // namespace freecut
