// The intersection stage leaves a chord on a cylinder straight without
// sampling it where a bound on the cut's bending says no sample could leave
// the chord tolerance (CutPathOptions::boundStraightChords): the paths must
// be the same, point for point, as when every chord is sampled.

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
                    bool boundStraightChords) {
    const SurfaceImage image(surface);
    CutPathOptions options;
    options.snapDistance = kSnapRelative * prepared.bbox.diagonal();
    options.chordTolerance = chordTolerance;
    options.boundStraightChords = boundStraightChords;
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

}  // namespace
}  // namespace freecut
