// Cuts of the third-party meshes in ../shared/meshes and of the project's
// assets: several seeded strokes each (straight, wavy, zigzag; world,
// perspective, orthographic), every invariant checked on every cut.

#include <cctype>
#include <random>

#include <gtest/gtest.h>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/cut/repair.h"
#include "freecut/io/mesh_io.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

constexpr int kStrokesPerMesh = 9;  // 3 shapes x 3 views

void cutSeveralTimes(const Mesh& mesh, const std::string& name) {
    const PreparedMesh prepared = prepareMesh(mesh);
    ASSERT_TRUE(prepared.closed) << name;
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    int cuts = 0;
    for (int i = 0; i < kStrokesPerMesh; ++i) {
        const test::RandomStrokeSpec spec{static_cast<test::StrokeShape>(i % 3), static_cast<test::StrokeView>(i / 3)};
        const Stroke stroke = test::randomStroke(prepared.bbox, rng, spec);
        const StrokeSurfaceResult surface = buildRuledSurface(stroke);
        ASSERT_EQ(surface.status, StrokeStatus::Ok);
        const CutResult result = cutMesh(mesh, prepared, surface.surface, test::openCut());
        const std::string label = name + " stroke " + std::to_string(i);
        ASSERT_TRUE(result.status == CutStatus::Cut || result.status == CutStatus::MissesMesh)
            << label << ": " << toString(result.status) << ": " << result.message;
        if (result.status != CutStatus::Cut) continue;
        ++cuts;
        test::expectValidOpenCut(mesh, surface.surface, result, label);
        EXPECT_GE(result.pieces.size(), 1u);
        const CutResult solid = cutMesh(mesh, prepared, surface.surface);
        if (solid.status == CutStatus::CapFailure && name == "camel.off") {
            continue;  // the camel's legs intersect: see Regression.CamelSelfIntersectingLegsGiveCapFailureNotGarbage
        }
        test::expectValidSolidCut(mesh, surface.surface, solid, label + " (capped)");
    }
    EXPECT_GE(cuts, kStrokesPerMesh / 2) << name << ": strokes through the middle must mostly cut";
}

// A file name as a test name: every character that is not a letter or digit becomes '_'.
std::string fileTestName(const ::testing::TestParamInfo<const char*>& file) {
    std::string name = file.param;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return name;
}

class SharedMeshCut : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedMeshCut, EveryCutKeepsTheInvariants) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const io::LoadResult loaded = io::readMeshFile(test::sharedMesh(GetParam()).string());
    ASSERT_TRUE(loaded.ok) << loaded.error;
    cutSeveralTimes(loaded.mesh, GetParam());
}

INSTANTIATE_TEST_SUITE_P(ClosedMeshes, SharedMeshCut,
                         ::testing::Values("fandisk.off", "xyz-calibration-cube-20mm.stl", "knot.ply", "bunny-8k.ply",
                                           "bunny-35k.off", "camel.off", "armadillo.obj", "spot.obj", "bob-small.ply",
                                           "fertility.off", "kitten.off", "Duck.glb", "BoxTextured.glb"),
                         fileTestName);

class AssetCut : public ::testing::TestWithParam<const char*> {};

TEST_P(AssetCut, EveryCutKeepsTheInvariants) {
    const io::LoadResult loaded = io::readMeshFile(test::assetPath(GetParam()).string());
    ASSERT_TRUE(loaded.ok) << loaded.error;
    cutSeveralTimes(loaded.mesh, GetParam());
}

INSTANTIATE_TEST_SUITE_P(Assets, AssetCut,
                         ::testing::Values("crate.glb", "box-3k.glb", "knot.glb", "fruit.glb", "capsule.glb", "rock.glb",
                                           "plank.glb"),
                         fileTestName);

TEST(SharedMeshCut, OpenInputIsRefusedUntouched) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const io::LoadResult loaded = io::readMeshFile(test::sharedMesh("stanford-bunny-original.obj").string());
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const Mesh copy = loaded.mesh;
    const PreparedMesh prepared = prepareMesh(loaded.mesh);
    std::mt19937_64 rng(5);
    const Stroke stroke = test::randomStroke(prepared.bbox, rng, {test::StrokeShape::Wavy, test::StrokeView::World});
    const CutResult result = cutMesh(loaded.mesh, prepared, stroke);
    EXPECT_EQ(result.status, CutStatus::NotClosed);
    EXPECT_TRUE(result.pieces.empty());
    EXPECT_EQ(loaded.mesh.indices, copy.indices);
}

// dragon-100k.ply has one doubled face (a zero-volume flap on one edge):
// removing the pair is safe, and then the dragon cuts like any closed mesh.
TEST(SharedMeshCut, DoubledFaceIsRepairedAndTheDragonCuts) {
    FREECUT_REQUIRE_SHARED_MESHES();
    const io::LoadResult loaded = io::readMeshFile(test::sharedMesh("dragon-100k.ply").string());
    ASSERT_TRUE(loaded.ok) << loaded.error;
    const PreparedMesh prepared = prepareMesh(loaded.mesh);
    EXPECT_FALSE(prepared.closed);
    const RepairResult repaired = removeDoubledFaces(loaded.mesh, prepared.welding);
    EXPECT_EQ(repaired.removedTriangles, 2u);
    EXPECT_TRUE(isValidSolid(analyzeMesh(repaired.mesh)));
    std::mt19937_64 rng(11);
    const Stroke stroke = test::randomStroke(prepared.bbox, rng, {test::StrokeShape::Wavy, test::StrokeView::Perspective});
    const StrokeSurfaceResult surface = buildRuledSurface(stroke);
    const CutResult result = cutMesh(loaded.mesh, prepared, surface.surface);
    EXPECT_EQ(result.stats.repairedTriangles, 2u);
    test::expectValidSolidCut(repaired.mesh, surface.surface, result, "dragon");

    CutOptions strict;
    strict.repairDoubledFaces = false;
    EXPECT_EQ(cutMesh(loaded.mesh, prepared, surface.surface, strict).status, CutStatus::NotClosed);
}

}  // namespace
}  // namespace freecut
