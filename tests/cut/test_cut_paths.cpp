// The intersection stage leaves a chord on a cylinder straight without
// sampling it where a bound on the cut's bending says no sample could leave
// the chord tolerance (CutPathOptions::boundStraightChords): the paths must
// be the same, point for point, as when every chord is sampled. It crosses
// the edges and traces the triangles on both threads when asked
// (CutPathOptions::parallel): the same paths, in the same order. And each
// edge is crossed from its first candidate triangle, found through the
// mesh's neighbours (SplitTopology::simpleEdges) or by a table of the edges
// met: the same paths either way.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "freecut/cut/cut.h"
#include "freecut/cut/tolerances.h"
#include "cut_checks.h"
#include "primitives.h"
#include "random_strokes.h"
#include "test_support.h"

namespace freecut {
namespace {

CutPaths tracePaths(const Mesh& mesh, const PreparedMesh& prepared, const RuledSurface& surface, double chordTolerance,
                    bool boundStraightChords, bool parallel = false, bool byNeighbours = false) {
    const SurfaceImage image(surface);
    CutPathOptions options;
    options.snapDistance = kSnapRelative * prepared.bbox.diagonal();
    options.chordTolerance = chordTolerance;
    options.boundStraightChords = boundStraightChords;
    options.parallel = parallel;
    const CandidateResult candidates = findCandidates(mesh, image, prepared.tree);
    if (byNeighbours) return traceCutPaths(mesh, prepared.welding, prepared.topology, candidates, surface, image, options);
    return traceCutPaths(mesh, prepared.welding, candidates, surface, image, options);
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

// Both threads cross the edges and trace the triangles in parts
// (CutPathOptions::parallel): everything must be as one pass makes it.
void expectSamePaths(const CutPaths& parallel, const CutPaths& serial, const std::string& label) {
    ASSERT_EQ(parallel.status, serial.status) << label;
    ASSERT_EQ(parallel.crossings.size(), serial.crossings.size()) << label;
    for (std::size_t c = 0; c < serial.crossings.size(); ++c) {
        EXPECT_EQ(parallel.crossings[c].low, serial.crossings[c].low) << label << " crossing " << c;
        EXPECT_EQ(parallel.crossings[c].high, serial.crossings[c].high) << label << " crossing " << c;
        EXPECT_EQ(parallel.crossings[c].hit.point, serial.crossings[c].hit.point) << label << " crossing " << c;
    }
    ASSERT_EQ(parallel.chords.size(), serial.chords.size()) << label;
    for (std::size_t c = 0; c < serial.chords.size(); ++c) {
        EXPECT_EQ(parallel.chords[c].triangle, serial.chords[c].triangle) << label << " chord " << c;
        EXPECT_EQ(parallel.chords[c].start, serial.chords[c].start) << label << " chord " << c;
        EXPECT_EQ(parallel.chords[c].end, serial.chords[c].end) << label << " chord " << c;
        EXPECT_EQ(parallel.chords[c].interiorBegin, serial.chords[c].interiorBegin) << label << " chord " << c;
        EXPECT_EQ(parallel.chords[c].interiorEnd, serial.chords[c].interiorEnd) << label << " chord " << c;
    }
    ASSERT_EQ(parallel.interior.size(), serial.interior.size()) << label;
    for (std::size_t p = 0; p < serial.interior.size(); ++p) {
        EXPECT_EQ(parallel.interior[p].position, serial.interior[p].position) << label << " point " << p;
        EXPECT_EQ(parallel.interior[p].triangle, serial.interior[p].triangle) << label << " point " << p;
    }
    EXPECT_EQ(parallel.snappedVertices, serial.snappedVertices) << label;
    ASSERT_EQ(parallel.snappedHits.size(), serial.snappedHits.size()) << label;
    for (std::size_t v = 0; v < serial.snappedHits.size(); ++v) {
        EXPECT_EQ(parallel.snappedHits[v].u, serial.snappedHits[v].u) << label << " snapped " << v;
        EXPECT_EQ(parallel.snappedHits[v].v, serial.snappedHits[v].v) << label << " snapped " << v;
    }
    ASSERT_EQ(parallel.loops.size(), serial.loops.size()) << label;
    for (std::size_t l = 0; l < serial.loops.size(); ++l) {
        EXPECT_EQ(parallel.loops[l].nodes, serial.loops[l].nodes) << label << " loop " << l;
    }
    EXPECT_EQ(parallel.candidateEdges, serial.candidateEdges) << label;
}

TEST(CutPaths, EdgesCrossedAndTrianglesTracedOnBothThreadsGiveTheSamePaths) {
    const Mesh sphere = test::makeIcosphere(1.0, 6);  // 81,920 triangles: cuts of several hundred candidates
    const PreparedMesh prepared = prepareMesh(sphere);
    std::mt19937_64 rng(20261216);
    std::size_t crossings = 0, interior = 0;
    for (int i = 0; i < test::kStrokeShapes * test::kStrokeViews; ++i) {
        const StrokeSurfaceResult surface = buildRuledSurface(test::randomStroke(prepared.bbox, rng, test::cycledSpec(i)));
        ASSERT_EQ(surface.status, StrokeStatus::Ok) << "stroke " << i;
        // The default tolerance, and one a hundred times finer, where chords bend enough to get interior points.
        for (const double relative : {kDefaultChordToleranceRelative, 0.01 * kDefaultChordToleranceRelative}) {
            const double tolerance = relative * prepared.bbox.diagonal();
            const std::string label = "stroke " + std::to_string(i) + " tolerance " + std::to_string(relative);
            const CutPaths serial = tracePaths(sphere, prepared, surface.surface, tolerance, true, false);
            expectSamePaths(tracePaths(sphere, prepared, surface.surface, tolerance, true, true), serial, label);
            expectSamePaths(tracePaths(sphere, prepared, surface.surface, tolerance, true, false, true), serial,
                            label + " (by neighbours)");
            expectSamePaths(tracePaths(sphere, prepared, surface.surface, tolerance, true, true, true), serial,
                            label + " (both threads, by neighbours)");
            crossings += serial.crossings.size();
            interior += serial.interior.size();
        }
    }
    EXPECT_GT(crossings, 1000u) << "the strokes must cross enough edges to be shared between the threads";
    EXPECT_GT(interior, 0u) << "some chords must bend (interior points renumbered across the parts)";
}

TEST(CutPaths, VerticesSnappedOnBothThreadsAreTheOnesOnePassSnaps) {
    // A plane through a column of the box's vertices: every part of the
    // candidate list meets snapped vertices, many of them in two parts.
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 40);
    const PreparedMesh prepared = prepareMesh(box);
    const RuledSurface plane = test::surfaceOf(test::planeAtX(0.0));
    const double tolerance = kDefaultChordToleranceRelative * prepared.bbox.diagonal();
    const CutPaths serial = tracePaths(box, prepared, plane, tolerance, true, false);
    const CutPaths parallel = tracePaths(box, prepared, plane, tolerance, true, true);
    ASSERT_TRUE(prepared.topology.simpleEdges);
    ASSERT_GE(findCandidates(box, SurfaceImage(plane), prepared.tree).triangles.size(), 256u)
        << "enough candidates to trace on both threads";
    EXPECT_GT(serial.snappedVertices.size(), 100u) << "the plane runs through a column of vertices";
    expectSamePaths(parallel, serial, "plane through vertices");
    expectSamePaths(tracePaths(box, prepared, plane, tolerance, true, true, true), serial,
                    "plane through vertices (by neighbours)");
}

// Without simple edges a triangle with no neighbour across an edge may share
// it with two others, and a triangle with two corners welded together has
// one edge twice: the neighbours cannot tell an edge's first triangle, so the
// table finds it. A fin (a third triangle on an edge of the box) and a
// collapsed triangle, each on the plane's way.
TEST(CutPaths, EdgesWithoutSimpleNeighboursAreFoundByTheTable) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 40);
    const RuledSurface plane = test::surfaceOf(test::planeAtX(0.01));
    for (const bool fin : {true, false}) {
        Mesh mesh = box;
        // The first candidate edge the plane crosses: a fin on it, or a triangle collapsed onto it.
        std::uint32_t a = 0, b = 0;
        for (std::uint32_t t : findCandidates(mesh, SurfaceImage(plane), prepareMesh(mesh).tree).triangles) {
            a = mesh.indices[3 * t];
            b = mesh.indices[3 * t + 1];
            if ((mesh.positions[a].x - 0.01) * (mesh.positions[b].x - 0.01) < 0.0) break;
        }
        ASSERT_LT((mesh.positions[a].x - 0.01) * (mesh.positions[b].x - 0.01), 0.0) << "a crossed edge";
        if (fin) {
            mesh.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]) + glm::dvec3(0.0, 0.0, 0.3));
            mesh.indices.insert(mesh.indices.end(), {a, b, static_cast<std::uint32_t>(mesh.positions.size() - 1)});
        } else {
            mesh.indices.insert(mesh.indices.end(), {a, b, a});
        }
        const PreparedMesh prepared = prepareMesh(mesh);
        const std::string label = fin ? "fin" : "collapsed triangle";
        EXPECT_FALSE(prepared.topology.simpleEdges) << label;
        const double tolerance = kDefaultChordToleranceRelative * prepared.bbox.diagonal();
        const CutPaths serial = tracePaths(mesh, prepared, plane, tolerance, true, false);
        EXPECT_GT(serial.crossings.size(), 100u) << label;
        expectSamePaths(tracePaths(mesh, prepared, plane, tolerance, true, true, true), serial, label);
    }
}

}  // namespace
}  // namespace freecut
