// The cutting core up to open pieces: analytic cases with exact answers.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "cut_checks.h"
#include "freecut/cut/cut.h"
#include "primitives.h"

namespace freecut {
namespace {

RuledSurface worldSurface(std::vector<glm::dvec3> curve, glm::dvec3 direction, StrokeMode mode,
                          bool interpolate = true) {
    Stroke stroke;
    stroke.kind = Stroke::Kind::World;
    stroke.world.curve = std::move(curve);
    stroke.world.direction = direction;
    stroke.world.mode = mode;
    stroke.world.interpolate = interpolate;
    const StrokeSurfaceResult built = buildRuledSurface(stroke);
    EXPECT_EQ(built.status, StrokeStatus::Ok);
    return built.surface;
}

TEST(CutCore, PlaneThroughCubeGivesOneLoopOfEightPointsAndTwoPieces) {
    const Mesh cube = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    const RuledSurface plane = worldSurface({{0.3, -5.0, 5.0}, {0.3, 5.0, 5.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(cube, plane, test::openCut());
    test::expectValidOpenCut(cube, plane, result, "cube x=0.3");
    ASSERT_EQ(result.pieces.size(), 2u);
    ASSERT_EQ(result.loops.size(), 1u);
    // 4 edges along x plus one diagonal on each of the 4 faces the plane crosses.
    EXPECT_EQ(result.loopPoints[0].size(), 8u);
    for (const glm::dvec3& p : result.loopPoints[0]) {
        EXPECT_NEAR(p.x, 0.3, 1e-12);
        EXPECT_NEAR(std::max(std::abs(p.y), std::abs(p.z)), 1.0, 1e-12) << "on the cube's surface";
    }
    // The two open pieces are the two boxes' side walls: areas 1.3/2 and 0.7/2 of the 4 walls, plus a face each.
    std::vector<double> areas;
    for (const Piece& piece : result.pieces) areas.push_back(surfaceArea(piece.mesh));
    std::sort(areas.begin(), areas.end());
    EXPECT_NEAR(areas[0], 4.0 + 4 * 2 * 0.7, 1e-12);
    EXPECT_NEAR(areas[1], 4.0 + 4 * 2 * 1.3, 1e-12);
}

TEST(CutCore, CylinderThroughSphereKeepsEveryPointOnBoth) {
    const Mesh sphere = test::makeIcosphere(1.0, 3);
    std::vector<glm::dvec3> arc;
    for (int i = 0; i <= 16; ++i) {
        const double a = -1.2 + 2.4 * i / 16.0;
        arc.emplace_back(std::sin(a) * 2.2, std::cos(a) * 2.2 - 2.0, 3.0);
    }
    const RuledSurface cylinder = worldSurface(arc, {0.0, 0.0, -1.0}, StrokeMode::Freeform);
    const CutResult result = cutMesh(sphere, cylinder, test::openCut());
    test::expectValidOpenCut(sphere, cylinder, result, "sphere by cylinder");
    EXPECT_EQ(result.pieces.size(), 2u);
    // Every loop point is on a triangle of the sphere (within the chord error of
    // the tessellation) and on the cylinder.
    for (const auto& loop : result.loopPoints) {
        for (const glm::dvec3& p : loop) EXPECT_LE(glm::length(p), 1.0 + 1e-12);
    }
}

TEST(CutCore, StrokeAcrossTorusTwiceGivesTwoLoopsAndTwoPieces) {
    const Mesh torus = test::makeTorus(2.0, 0.5, 48, 24);
    const RuledSurface plane = worldSurface({{-4.0, 0.31, 3.0}, {4.0, 0.31, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(torus, plane, test::openCut());
    test::expectValidOpenCut(torus, plane, result, "torus across");
    EXPECT_EQ(result.loops.size(), 2u);
    EXPECT_EQ(result.pieces.size(), 2u);
}

TEST(CutCore, StrokeAcrossOneArmOfTorusLeavesOnePieceWithTwoSides) {
    const Mesh torus = test::makeTorus(2.0, 0.5, 48, 24);
    const RuledSurface plane = worldSurface({{1.0, -4.0, 3.0}, {1.0, -1.0, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    // The stroke ends at y=-1, inside the hole: it crosses the ring's lower arm only.
    const CutResult result = cutMesh(torus, plane, test::openCut());
    test::expectValidOpenCut(torus, plane, result, "torus one arm");
    EXPECT_EQ(result.loops.size(), 1u);
    ASSERT_EQ(result.pieces.size(), 1u);
    EXPECT_EQ(result.pieces[0].loops.size(), 2u) << "the C-shaped piece is bounded by both sides of the loop";
}

TEST(CutCore, StrokeEndingInsideTheSilhouetteCutsNothing) {
    const Mesh sphere = test::makeIcosphere(1.0, 2);
    const RuledSurface plane = worldSurface({{-3.0, 0.1, 3.0}, {0.2, 0.1, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(sphere, plane, test::openCut());
    EXPECT_EQ(result.status, CutStatus::EndsInsideMesh);
    EXPECT_TRUE(result.pieces.empty());
}

TEST(CutCore, StrokeMissingTheMeshSaysSo) {
    const Mesh sphere = test::makeIcosphere(1.0, 2);
    const RuledSurface plane = worldSurface({{-3.0, 2.0, 3.0}, {3.0, 2.0, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    EXPECT_EQ(cutMesh(sphere, plane, test::openCut()).status, CutStatus::MissesMesh);
}

TEST(CutCore, PlaneThroughExistingVerticesSnapsAndStaysValid) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 4);  // lattice vertices at x = 0
    const RuledSurface plane = worldSurface({{0.0, -5.0, 5.0}, {0.0, 5.0, 5.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(box, plane, test::openCut());
    test::expectValidOpenCut(box, plane, result, "box at lattice plane");
    EXPECT_EQ(result.pieces.size(), 2u);
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// A vertical screen line through the centre pixel spans the same plane (the
// one holding the view axis) in both projections, so both cut the same loop.
TEST(CutCore, PerspectiveAndOrthographicAgreeOnTheViewAxisPlane) {
    const Mesh sphere = test::makeIcosphere(1.0, 3);
    Stroke stroke;
    stroke.kind = Stroke::Kind::Screen;
    stroke.screen.camera.eye = {0.0, 0.0, 5.0};
    stroke.screen.camera.target = {0.0, 0.0, 0.0};
    stroke.screen.camera.up = {0.0, 1.0, 0.0};
    stroke.screen.camera.viewport = {800.0, 600.0};
    stroke.screen.camera.orthoHeight = 4.0;
    stroke.screen.points = {{400.0, -100.0}, {400.0, 700.0}};
    stroke.screen.mode = StrokeMode::Line;
    const CutResult perspective = cutMesh(sphere, stroke, test::openCut());
    stroke.screen.camera.projection = Projection::Orthographic;
    const CutResult orthographic = cutMesh(sphere, stroke, test::openCut());
    ASSERT_EQ(perspective.status, CutStatus::Cut);
    ASSERT_EQ(orthographic.status, CutStatus::Cut);
    ASSERT_EQ(perspective.loopPoints.size(), 1u);
    ASSERT_EQ(orthographic.loopPoints.size(), 1u);
    ASSERT_EQ(perspective.loopPoints[0].size(), orthographic.loopPoints[0].size());
    std::vector<glm::dvec3> a = perspective.loopPoints[0], b = orthographic.loopPoints[0];
    auto byCoordinates = [](const glm::dvec3& p, const glm::dvec3& q) {
        return p.y != q.y ? p.y < q.y : p.z < q.z;
    };
    std::sort(a.begin(), a.end(), byCoordinates);
    std::sort(b.begin(), b.end(), byCoordinates);
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NEAR(glm::length(a[i] - b[i]), 0.0, 1e-12);
        EXPECT_NEAR(a[i].x, 0.0, 1e-12);
    }
}

// The crate is 12 triangles: an S-shaped stroke across a face must cut an S,
// following the surface inside each triangle rather than chords between edges.
TEST(CutCore, SShapedStrokeCutsAnSIntoTheTwelveTriangleCrate) {
    const Mesh crate = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    std::vector<glm::dvec3> curve;
    for (int i = 0; i <= 40; ++i) {
        const double y = -1.6 + 3.2 * i / 40.0;
        curve.emplace_back(0.5 * std::sin(2.0 * y), y, 3.0);
    }
    const RuledSurface surface = worldSurface(curve, {0.0, 0.0, -1.0}, StrokeMode::Freeform);
    const CutResult result = cutMesh(crate, surface, test::openCut());
    test::expectValidOpenCut(crate, surface, result, "S on crate");
    ASSERT_EQ(result.loopPoints.size(), 1u);
    // On the front face (z = 1) the loop follows x = 0.5 sin(2y) to the chord tolerance.
    const double tolerance = kDefaultChordToleranceRelative * std::sqrt(12.0);
    int onFront = 0;
    for (const glm::dvec3& p : result.loopPoints[0]) {
        if (std::abs(p.z - 1.0) > 1e-12) continue;
        ++onFront;
        // 1e-5: the interpolating B-spline's own distance from the sine between its 41 samples.
        EXPECT_NEAR(p.x, 0.5 * std::sin(2.0 * p.y), 1e-5) << "every loop point is on the S";
    }
    EXPECT_GT(onFront, 10) << "many points along the S on one face, not 2-3 chord ends";
    // And between consecutive points the polyline stays within the chord tolerance of the S.
    const std::vector<glm::dvec3>& loop = result.loopPoints[0];
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const glm::dvec3 &p = loop[i], &q = loop[(i + 1) % loop.size()];
        if (std::abs(p.z - 1.0) > 1e-12 || std::abs(q.z - 1.0) > 1e-12) continue;
        const glm::dvec3 m = 0.5 * (p + q);
        double distance = 1e300;  // from the chord's middle to the S, sampled finely around it
        for (int k = -2000; k <= 2000; ++k) {
            const double y = m.y + 0.25 * k / 2000.0;
            distance = std::min(distance, glm::length(glm::dvec2(m.x - 0.5 * std::sin(2.0 * y), m.y - y)));
        }
        EXPECT_LE(distance, tolerance + 1e-5);
    }
}

}  // namespace
}  // namespace freecut

namespace freecut {
namespace {

// On the crate's front face (two triangles split by the diagonal y = x) a
// curve running just above the diagonal with a dip below it enters the lower
// triangle through the diagonal and leaves it through the diagonal again.
TEST(CutCore, CurveEnteringAndLeavingThroughTheSameEdge) {
    const Mesh crate = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 1);
    std::vector<glm::dvec3> curve;
    for (int i = 0; i <= 80; ++i) {
        const double x = -1.2 + 2.4 * i / 80.0;
        curve.emplace_back(x, x + 0.1 - 0.3 * std::exp(-(x - 0.3) * (x - 0.3) / 0.01), 3.0);
    }
    const RuledSurface surface = worldSurface(curve, {0.0, 0.0, -1.0}, StrokeMode::Freeform);
    const CutResult open = cutMesh(crate, surface, test::openCut());
    test::expectValidOpenCut(crate, surface, open, "same edge, open");
    // Does the front face's diagonal get crossed twice? Look for two loop
    // points on z = 1 with y = x.
    int onDiagonal = 0;
    for (const glm::dvec3& p : open.loopPoints.at(0)) {
        if (std::abs(p.z - 1.0) < 1e-12 && std::abs(p.x - p.y) < 1e-9) ++onDiagonal;
    }
    EXPECT_EQ(onDiagonal, 2);
    test::expectValidSolidCut(crate, surface, cutMesh(crate, surface), "same edge, capped");
}

}  // namespace
}  // namespace freecut
