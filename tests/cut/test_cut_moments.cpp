// A piece's volume and centroid are not summed over its mesh: the split gives
// each piece its triangles' moments and the merge carries them (adding the
// caps, subtracting what it cancels or subtracts, adding what it makes).
// They must equal a pass over the final piece, for every mesh of the suite,
// every kind of stroke, and the cuts that run along a face (the merge's
// coplanar subtraction).

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "freecut/io/mesh_io.h"
#include "primitives.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

void expectCarriedMomentsMatchThePieces(const Mesh& mesh, const std::string& name) {
    const test::CutInput input = test::cutInput(mesh);
    ASSERT_TRUE(input.prepared.closed) << name;
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    const int strokes = test::kStrokeShapes * test::kStrokeViews;
    int cuts = 0;
    for (int i = 0; i < strokes; ++i) {
        const Stroke stroke = test::randomStroke(input.prepared.bbox, rng, test::cycledSpec(i));
        const CutResult result = cutMesh(mesh, input.prepared, stroke);
        if (result.status != CutStatus::Cut) continue;
        ++cuts;
        for (std::size_t p = 0; p < result.pieces.size(); ++p) {
            EXPECT_EQ(test::carriedMomentsFailure(input, result.pieces[p]), "")
                << name << " stroke " << i << " piece " << p;
        }
    }
    EXPECT_GE(cuts, strokes / 2) << name << ": strokes through the middle must mostly cut";
}

TEST(CutMoments, CarriedVolumeAndCentroidMatchThePiecesOnAnIcosphere) {
    expectCarriedMomentsMatchThePieces(test::makeIcosphere(1.0, 4), "icosphere");
}

TEST(CutMoments, CarriedVolumeAndCentroidMatchThePiecesOnAUvSphereFarFromTheOrigin) {
    expectCarriedMomentsMatchThePieces(test::makeUVSphere(0.5, 40, 80, glm::dvec3(1e4, -2e4, 3e3)), "far sphere");
}

TEST(CutMoments, CarriedVolumeAndCentroidMatchThePiecesOnATorus) {
    expectCarriedMomentsMatchThePieces(test::makeTorus(1.0, 0.3, 64, 24), "torus");
}

// An axis-aligned cut through a box's vertices runs along its faces: caps
// cancel against faces and the coplanar subtraction re-triangulates them.
TEST(CutMoments, CarriedVolumeAndCentroidMatchThePiecesWhenTheCutRunsAlongFaces) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 2);
    const test::CutInput input = test::cutInput(box);
    for (const double x : {-1.0, 0.0, 0.5}) {
        const CutResult result = cutMesh(box, input.prepared, test::planeAtX(x));
        if (result.status != CutStatus::Cut) continue;
        for (std::size_t p = 0; p < result.pieces.size(); ++p) {
            EXPECT_EQ(test::carriedMomentsFailure(input, result.pieces[p]), "") << "x = " << x << " piece " << p;
        }
    }
}

TEST(CutMoments, CarriedVolumeAndCentroidMatchThePiecesOnTheSharedMeshes) {
    FREECUT_REQUIRE_SHARED_MESHES();
    for (const char* name : {"fandisk.off", "knot.ply", "bunny-8k.ply", "camel.off", "armadillo.obj", "bunny-35k.off",
                             "fertility.off", "spot.obj", "kitten.off", "Duck.glb"}) {
        const io::LoadResult loaded = io::readMeshFile(test::sharedMesh(name).string());
        ASSERT_TRUE(loaded.ok) << name << ": " << loaded.error;
        expectCarriedMomentsMatchThePieces(loaded.mesh, name);
    }
}

}  // namespace
}  // namespace freecut
