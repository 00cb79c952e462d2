// Cuts the cutter could not do when the property test and the soak found
// them (their regressions in test_regressions.cpp now cut them): each must
// stay safe, either valid pieces or a documented refusal with no pieces.
// Before the seam check in cut.cpp, four of them returned broken pieces (a
// non-manifold edge, an empty piece, a zero-volume piece).

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/io/mesh_io.h"
#include "freecut/io/stroke_io.h"
#include "primitives.h"
#include "test_support.h"

namespace freecut {
namespace {

struct HardCut {
    const char* name;
    const char* mesh;    ///< "box-1" (the 12-triangle unit box), an asset (.glb) or a shared mesh
    const char* stroke;  ///< under tests/data/regressions/
};

const HardCut kHardCuts[] = {
    {"box1_perspective_wavy", "box-1", "box1_seed_9835_non_manifold_edge.json"},
    {"crate_orthographic", "crate.glb", "crate_seed_17583200972833127_non_manifold_edge.json"},
    {"plank", "plank.glb", "plank_seed_45272326849168019_empty_piece.json"},
    {"rock", "rock.glb", "rock_seed_55319810132672519_false_ends_inside.json"},
    {"xyz_cube_cap_crossing", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_40762091497324929_cap_crossing.json"},
    {"xyz_cube_zero_volume", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_40762091497325079_zero_volume_piece.json"},
    // The soak's remaining refusals on 385,274 cuts after the fixes of
    // 2026-12-16 (seeds 200,001-585,274): still refused, never broken, but
    // bob-small 386405 and calibration cube 514017, which cut since flat
    // loops have no vote on the caps' inside, crate 580111, which cuts
    // since the retries put Steiner points where a cap of loop points
    // leaves the surface, and box-1 508023, a fitted loop inside one
    // triangle, which cuts since the fit keeps a corner there
    // (test_regressions.cpp).
    {"soak_bob_small_386405", "bob-small.ply", "bob_small_seed_386405_cap_inside_mismatch.json"},
    {"soak_box1_508023", "box-1", "box1_seed_508023_cap_region_without_piece.json"},
    {"soak_crate_580111", "crate.glb", "crate_seed_580111_geometry_failure.json"},
    {"soak_xyz_cube_514017", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_514017_cap_inside_mismatch.json"},
    // From the long soak of the code before those fixes (b4a809e): of its 72
    // saved failures on file meshes these two were still refused after them
    // (334323 cuts now, as crate 580111; 396770 since two loops crossing in
    // the domain where their curves do not are separated, caps.cpp).
    {"soak_xyz_cube_334323", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_334323_geometry_failure.json"},
    {"soak_xyz_cube_396770", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_396770_cap_failure.json"},
    // The soak of seeds 7,000,001-7,308,810 after the flat-lens and
    // degenerate-cap fixes: its three failures, each refused the same way
    // before them (crate 7287315 cuts now, as crate 580111; rock 7255571
    // cuts on its first grid at 010d5d3, not bisected among 6104486-1472483).
    // The cube's 32 screen points do not cross, but the cubic
    // fitted to them did (a small loop at u 0.363-0.373), so three sheets
    // of the surface crossed one triangle: SelfIntersectingStroke. It cuts
    // since the fit keeps a corner there (stroke_fit.cpp; test_regressions.cpp).
    {"soak_rock_7255571", "rock.glb", "rock_seed_7255571_geometry_failure.json"},
    {"soak_crate_7287315", "crate.glb", "crate_seed_7287315_geometry_failure.json"},
    {"soak_xyz_cube_7250107", "xyz-calibration-cube-20mm.stl", "xyz_cube_seed_7250107_chords_cross.json"},
    // The one failure of seeds 8,000,001-8,249,474: a world stroke whose
    // fitted curve, seen along its direction, crossed itself (u 0.547 and
    // 0.557) over the plank where its points do not: a fitted loop like the
    // cube's, which cuts since.
    {"soak_plank_8037099", "plank.glb", "plank_seed_8037099_self_crossing_stroke.json"},
};

class HardCutIsSafe : public ::testing::TestWithParam<HardCut> {};

TEST_P(HardCutIsSafe, GivesValidPiecesOrADocumentedRefusal) {
    const HardCut& c = GetParam();
    const std::string mesh = c.mesh;
    Mesh input;
    if (mesh == "box-1") {
        input = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    } else {
        const bool asset = mesh.ends_with(".glb");
        if (!asset && !test::sharedMeshesAvailable()) GTEST_SKIP() << "../shared/meshes is absent";
        const io::LoadResult loaded =
            io::readMeshFile((asset ? test::assetPath(mesh) : test::sharedMesh(mesh)).string());
        ASSERT_TRUE(loaded.ok) << loaded.error;
        input = loaded.mesh;
    }
    const io::StrokeFileResult strokes = io::readStrokeFile(test::testDataPath("regressions/" + std::string(c.stroke)).string());
    ASSERT_TRUE(strokes.ok && !strokes.strokes.empty()) << strokes.error;
    const StrokeSurfaceResult surface = buildRuledSurface(strokes.strokes.front());
    ASSERT_EQ(surface.status, StrokeStatus::Ok);
    const Mesh before = input;
    const CutResult result = cutMesh(input, surface.surface);
    EXPECT_EQ(input.positions, before.positions) << "the input is never modified";
    EXPECT_EQ(input.indices, before.indices);
    if (result.status == CutStatus::Cut) {
        test::expectValidSolidCut(input, surface.surface, result, c.name);
        return;
    }
    const std::set<CutStatus> documented{CutStatus::GeometryFailure, CutStatus::CapFailure, CutStatus::EndsInsideMesh,
                                         CutStatus::SelfIntersectingStroke};
    EXPECT_EQ(documented.count(result.status), 1u) << toString(result.status);
    EXPECT_TRUE(result.pieces.empty()) << "a refusal returns no pieces";
    EXPECT_FALSE(result.message.empty()) << "a refusal says why";
}

INSTANTIATE_TEST_SUITE_P(Regressions, HardCutIsSafe, ::testing::ValuesIn(kHardCuts),
                         [](const ::testing::TestParamInfo<HardCut>& hardCut) { return std::string(hardCut.param.name); });

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// A cut across one arm of a ring (the torus's tube at x = 2, the stroke
// ending in the hole) does not separate it: one piece lies on both sides of
// the loop, and its two caps would coincide, the piece touching itself along
// them (by position a non-manifold surface; the seam's edge check saw only
// some of these). Refused with GeometryFailure before any cap is merged;
// without caps the open C-shaped piece is valid.
TEST(Refusals, CutAcrossOneArmOfARingIsGeometryFailure) {
    const Mesh torus = test::makeTorus(2.0, 0.6, 40, 20);
    for (double y : {0.0, 0.3}) {  // y = 0 runs through a ring of the tube's vertices
        SCOPED_TRACE("y = " + std::to_string(y));
        const RuledSurface surface = test::surfaceOf(test::worldLine({1.0, y, 5.0}, {5.0, y, 5.0}));
        const CutResult result = cutMesh(torus, surface);
        EXPECT_EQ(result.status, CutStatus::GeometryFailure) << result.message;
        EXPECT_TRUE(result.pieces.empty());
        EXPECT_NE(result.message.find("ring"), std::string::npos) << result.message;
        test::expectValidOpenCut(torus, surface, cutMesh(torus, surface, test::openCut()), "open C");
    }
}

}  // namespace
}  // namespace freecut
