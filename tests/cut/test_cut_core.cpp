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
    const CutResult result = cutMesh(cube, plane);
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
    const CutResult result = cutMesh(sphere, cylinder);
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
    const CutResult result = cutMesh(torus, plane);
    test::expectValidOpenCut(torus, plane, result, "torus across");
    EXPECT_EQ(result.loops.size(), 2u);
    EXPECT_EQ(result.pieces.size(), 2u);
}

TEST(CutCore, StrokeAcrossOneArmOfTorusLeavesOnePieceWithTwoSides) {
    const Mesh torus = test::makeTorus(2.0, 0.5, 48, 24);
    const RuledSurface plane = worldSurface({{1.0, -4.0, 3.0}, {1.0, -1.0, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    // The stroke ends at y=-1, inside the hole: it crosses the ring's lower arm only.
    const CutResult result = cutMesh(torus, plane);
    test::expectValidOpenCut(torus, plane, result, "torus one arm");
    EXPECT_EQ(result.loops.size(), 1u);
    ASSERT_EQ(result.pieces.size(), 1u);
    EXPECT_EQ(result.pieces[0].loops.size(), 2u) << "the C-shaped piece is bounded by both sides of the loop";
}

TEST(CutCore, StrokeEndingInsideTheSilhouetteCutsNothing) {
    const Mesh sphere = test::makeIcosphere(1.0, 2);
    const RuledSurface plane = worldSurface({{-3.0, 0.1, 3.0}, {0.2, 0.1, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(sphere, plane);
    EXPECT_EQ(result.status, CutStatus::EndsInsideMesh);
    EXPECT_TRUE(result.pieces.empty());
}

TEST(CutCore, StrokeMissingTheMeshSaysSo) {
    const Mesh sphere = test::makeIcosphere(1.0, 2);
    const RuledSurface plane = worldSurface({{-3.0, 2.0, 3.0}, {3.0, 2.0, 3.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    EXPECT_EQ(cutMesh(sphere, plane).status, CutStatus::MissesMesh);
}

TEST(CutCore, PlaneThroughExistingVerticesSnapsAndStaysValid) {
    const Mesh box = test::makeBox(glm::dvec3(-1.0), glm::dvec3(1.0), 4);  // lattice vertices at x = 0
    const RuledSurface plane = worldSurface({{0.0, -5.0, 5.0}, {0.0, 5.0, 5.0}}, {0.0, 0.0, -1.0}, StrokeMode::Line);
    const CutResult result = cutMesh(box, plane);
    test::expectValidOpenCut(box, plane, result, "box at lattice plane");
    EXPECT_EQ(result.pieces.size(), 2u);
}

}  // namespace
}  // namespace freecut
