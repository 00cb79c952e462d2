// The intersection stage leaves a chord on a cylinder straight without
// sampling it where a bound on the cut's bending says no sample could leave
// the chord tolerance (CutPathOptions::boundStraightChords): the paths must
// be the same, point for point, as when every chord is sampled. It crosses
// the edges on both threads when asked (CutPathOptions::parallel): the same
// crossings in the same order.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/tolerances.h"
#include "primitives.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

CutPaths tracePaths(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface, double chordTolerance,
                    bool boundStraightChords, bool parallel = false) {
    const SurfaceImage image(surface);
    CutPathOptions options;
    options.snapDistance = kSnapRelative * prepared.bbox.diagonal();
    options.chordTolerance = chordTolerance;
    options.boundStraightChords = boundStraightChords;
    options.parallel = parallel;
    return traceCutPaths(mesh, prepared.welding, findCandidates(mesh, image, prepared.tree), surface, image, options);
}

void expectBoundedChordsKeepEveryPoint(const Mesh& mesh, const std::string& name) {
    const PreparedMesh prepared = prepareMesh(mesh);
    std::mt19937_64 rng(std::hash<std::string>{}(name));
    const int strokes = test::kStrokeShapes * test::kStrokeViews;
    std::size_t interior = 0, cylinderChords = 0;
    for (int i = 0; i < strokes; ++i) {
        const std::string label = name + " stroke " + std::to_string(i);
        const StrokeSurfaceResult surface = buildRuledSurface(test::randomStroke(prepared.bbox, rng, test::cycledSpec(i)));
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << label;
        // The default tolerance, and one a hundred times finer, where most chords bend too much to skip.
        for (const double relative : {kDefaultChordToleranceRelative, 0.01 * kDefaultChordToleranceRelative}) {
            const double tolerance = relative * prepared.bbox.diagonal();
            const CutPaths bounded = tracePaths(mesh, prepared, surface.surface, tolerance, true);
            const CutPaths sampled = tracePaths(mesh, prepared, surface.surface, tolerance, false);
            ASSERT_EQ(bounded.status, sampled.status) << label;
            ASSERT_EQ(bounded.chords.size(), sampled.chords.size()) << label;
            ASSERT_EQ(bounded.interior.size(), sampled.interior.size()) << label;
            for (std::size_t p = 0; p < bounded.interior.size(); ++p) {
                EXPECT_EQ(bounded.interior[p].position, sampled.interior[p].position) << label << " point " << p;
                EXPECT_EQ(bounded.interior[p].triangle, sampled.interior[p].triangle) << label << " point " << p;
            }
            interior += bounded.interior.size();
            cylinderChords += surface.surface.kind == SurfaceKind::Cylinder ? bounded.chords.size() : 0;
        }
    }
    EXPECT_GT(interior, 0u) << name << ": the strokes must bend enough to need interior points somewhere";
    EXPECT_GT(cylinderChords, 0u) << name << ": some strokes must be cylinders (the bound is for them)";
}

TEST(CutPaths, BoundedStraightChordsKeepEveryPointOnAnIcosphere) {
    expectBoundedChordsKeepEveryPoint(test::makeIcosphere(1.0, 4), "icosphere");
}

TEST(CutPaths, BoundedStraightChordsKeepEveryPointOnATorus) {
    expectBoundedChordsKeepEveryPoint(test::makeTorus(1.0, 0.3, 64, 24), "torus");
}

TEST(CutPaths, BoundedStraightChordsKeepEveryPointOnAFarUvSphere) {
    expectBoundedChordsKeepEveryPoint(test::makeUVSphere(0.5, 40, 80, glm::dvec3(1e4, -2e4, 3e3)), "far sphere");
}

TEST(CutPaths, EdgesCrossedOnBothThreadsGiveTheSameCrossingsInTheSameOrder) {
    const Mesh sphere = test::makeIcosphere(1.0, 6);  // 81,920 triangles: cuts of several hundred candidates
    const PreparedMesh prepared = prepareMesh(sphere);
    std::mt19937_64 rng(20261216);
    const double tolerance = kDefaultChordToleranceRelative * prepared.bbox.diagonal();
    std::size_t crossings = 0;
    for (int i = 0; i < test::kStrokeShapes * test::kStrokeViews; ++i) {
        const StrokeSurfaceResult surface = buildRuledSurface(test::randomStroke(prepared.bbox, rng, test::cycledSpec(i)));
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << "stroke " << i;
        const CutPaths serial = tracePaths(sphere, prepared, surface.surface, tolerance, true, false);
        const CutPaths parallel = tracePaths(sphere, prepared, surface.surface, tolerance, true, true);
        ASSERT_EQ(parallel.status, serial.status) << "stroke " << i;
        ASSERT_EQ(parallel.crossings.size(), serial.crossings.size()) << "stroke " << i;
        for (std::size_t c = 0; c < serial.crossings.size(); ++c) {
            EXPECT_EQ(parallel.crossings[c].low, serial.crossings[c].low) << "stroke " << i << " crossing " << c;
            EXPECT_EQ(parallel.crossings[c].high, serial.crossings[c].high) << "stroke " << i << " crossing " << c;
            EXPECT_EQ(parallel.crossings[c].hit.point, serial.crossings[c].hit.point) << "stroke " << i << " crossing " << c;
        }
        ASSERT_EQ(parallel.loops.size(), serial.loops.size()) << "stroke " << i;
        for (std::size_t l = 0; l < serial.loops.size(); ++l) {
            ASSERT_EQ(parallel.loops[l].nodes.size(), serial.loops[l].nodes.size()) << "stroke " << i << " loop " << l;
        }
        EXPECT_EQ(parallel.candidateEdges, serial.candidateEdges) << "stroke " << i;
        crossings += serial.crossings.size();
    }
    EXPECT_GT(crossings, 1000u) << "the strokes must cross enough edges to be shared between the threads";
}

}  // namespace
}  // namespace freecut
