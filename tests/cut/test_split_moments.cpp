// The split gives each piece the volume moments of its triangles without a
// pass over them (its clean patches' moments, summed once per mesh by
// splitTopology, plus its other triangles'): they must equal the moments
// summed over the piece's own mesh, for every mesh of the suite and every
// kind of stroke. Together the pieces are the input re-triangulated, so
// their volumes add up to the input's.

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/tolerances.h"
#include "freecut/io/mesh_io.h"
#include "cut_checks.h"
#include "primitives.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

// Relative to the input's volume (and volume x diagonal for the first moment):
// the two sums differ only in the order of their terms.
constexpr double kMomentsRelative = 1e-9;

void expectSplitMomentsMatchThePieces(const Mesh& mesh, const std::string& name) {
    const PreparedMesh prepared = prepareMesh(mesh);
    ASSERT_TRUE(prepared.closed) << name;
    const double diagonal = prepared.bbox.diagonal();
    const double volumeTolerance = kMomentsRelative * std::abs(prepared.volume);
    const double momentTolerance = volumeTolerance * diagonal;
    const glm::dvec3& reference = prepared.topology.momentReference;
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    const int strokes = test::kStrokeShapes * test::kStrokeViews;
    int splits = 0;
    for (int i = 0; i < strokes; ++i) {
        const std::string label = name + " stroke " + std::to_string(i);
        const StrokeSurfaceResult surface = buildRuledSurface(test::randomStroke(prepared.bbox, rng, test::cycledSpec(i)));
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << label;
        const CutPaths paths = test::defaultCutPaths(mesh, prepared, surface.surface);
        if (paths.status != CutPathStatus::Ok) continue;
        const SplitResult split =
            splitMesh(mesh, prepared.welding, prepared.topology, paths, degenerateAreaThreshold(prepared.bbox));
        if (split.status != SplitStatus::Ok) continue;
        ++splits;
        EXPECT_GE(split.pieces.size(), 1u) << label;
        double total = 0.0;
        for (std::size_t p = 0; p < split.pieces.size(); ++p) {
            const SplitPiece& piece = split.pieces[p];
            const VolumeMoments direct = volumeMoments(piece.mesh, reference);
            EXPECT_EQ(piece.moments.reference, reference) << label << " piece " << p;
            EXPECT_NEAR(piece.moments.volume, direct.volume, volumeTolerance) << label << " piece " << p;
            for (int k = 0; k < 3; ++k) {
                EXPECT_NEAR(piece.moments.firstMoment[k], direct.firstMoment[k], momentTolerance) << label << " piece " << p;
            }
            total += piece.moments.volume;
        }
        EXPECT_NEAR(total, prepared.volume, volumeTolerance) << label;
    }
    EXPECT_GE(splits, strokes / 2) << name << ": strokes through the middle must mostly cut";
}

TEST(SplitMoments, MatchThePiecesOnAnIcosphere) { expectSplitMomentsMatchThePieces(test::makeIcosphere(1.0, 4), "icosphere"); }

TEST(SplitMoments, MatchThePiecesOnAUvSphereFarFromTheOrigin) {
    expectSplitMomentsMatchThePieces(test::makeUVSphere(0.5, 40, 80, glm::dvec3(1e4, -2e4, 3e3)), "far sphere");
}

TEST(SplitMoments, MatchThePiecesOnATorus) { expectSplitMomentsMatchThePieces(test::makeTorus(1.0, 0.3, 64, 24), "torus"); }

TEST(SplitMoments, MatchThePiecesOnTheSharedMeshes) {
    FREECUT_REQUIRE_SHARED_MESHES();
    for (const char* name : {"fandisk.off", "knot.ply", "bunny-8k.ply", "camel.off", "armadillo.obj", "bunny-35k.off", "fertility.off",
                             "spot.obj", "kitten.off", "Duck.glb"}) {
        const io::LoadResult loaded = io::readMeshFile(test::sharedMesh(name).string());
        ASSERT_TRUE(loaded.ok) << name << ": " << loaded.error;
        expectSplitMomentsMatchThePieces(loaded.mesh, name);
    }
}

}  // namespace
}  // namespace freecut
