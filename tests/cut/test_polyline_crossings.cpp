// Crossings of a polyline with itself in the plane (the stroke fit's loop check).

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "../../modules/cut/src/polyline_crossings.h"

namespace freecut::detail {
namespace {

using Points = std::vector<glm::dvec2>;

/// A lemniscate that crosses itself at the origin, at a quarter and three
/// quarters of the way (the ends, at (1, 0) and just short of it, do not meet).
Points figureEight(int count) {
    Points points;
    for (int i = 0; i <= count; ++i) {
        const double t = (2.0 * std::numbers::pi - 0.1) * i / count + 0.05;
        points.emplace_back(std::cos(t), std::sin(t) * std::cos(t));
    }
    return points;
}

TEST(PolylineCrossings, FigureEightCrossesOnceAtItsMiddle) {
    const Points eight = figureEight(200);
    for (const double cell : {1e-3, 0.05, 10.0}) {
        const std::vector<PolylineCrossing> crossings = polylineCrossings(eight, cell);
        ASSERT_EQ(crossings.size(), 1u) << cell;
        EXPECT_NEAR(crossings[0].point.x, 0.0, 1e-4);  // chords of the curve
        EXPECT_NEAR(crossings[0].point.y, 0.0, 1e-4);
        EXPECT_NEAR(crossings[0].first, 50.0, 1.0);
        EXPECT_NEAR(crossings[0].second, 150.0, 1.0);
    }
}

TEST(PolylineCrossings, ZigzagAndWaveDoNotCrossAndTurnWithinAHalfTurn) {
    Points zigzag, wave;
    for (int i = 0; i < 40; ++i) {
        zigzag.emplace_back(10.0 * i, i % 2 == 0 ? 0.0 : 30.0);  // corners of 143 degrees
        wave.emplace_back(0.1 * i, std::sin(0.5 * i));
    }
    EXPECT_TRUE(turnsWithinHalfTurn(zigzag));
    EXPECT_TRUE(turnsWithinHalfTurn(wave));
    EXPECT_TRUE(polylineCrossings(zigzag, 1.0).empty());
    EXPECT_TRUE(polylineCrossings(wave, 1.0).empty());
}

TEST(PolylineCrossings, TurningBeyondAHalfTurnIsSearched) {
    // A spiral turns far beyond pi without crossing; a hook that comes back
    // across its start crosses once.
    Points spiral, hook;
    for (int i = 0; i <= 300; ++i) {
        const double t = 0.05 * i;
        spiral.emplace_back((1.0 + t) * std::cos(t), (1.0 + t) * std::sin(t));
    }
    EXPECT_FALSE(turnsWithinHalfTurn(spiral));
    EXPECT_TRUE(polylineCrossings(spiral, 0.1).empty());
    hook = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 2.0}, {2.0, 2.0}, {2.0, -1.0}};
    EXPECT_FALSE(turnsWithinHalfTurn(hook));
    const std::vector<PolylineCrossing> crossings = polylineCrossings(hook, 0.5);
    ASSERT_EQ(crossings.size(), 1u);
    EXPECT_DOUBLE_EQ(crossings[0].first, 0.5);
    EXPECT_DOUBLE_EQ(crossings[0].second, 3.0 + 2.0 / 3.0);
    EXPECT_EQ(crossings[0].point, glm::dvec2(2.0, 0.0));
}

TEST(PolylineCrossings, TouchingRetracingAndRepeatedPointsAreNoCrossing) {
    // A vertex on another segment, a segment retraced back, a repeated point.
    const Points touch = {{0.0, 0.0}, {4.0, 0.0}, {4.0, 2.0}, {2.0, 2.0}, {2.0, 0.0}, {2.0, -1.0}};
    EXPECT_TRUE(polylineCrossings(touch, 0.5).empty());
    const Points retrace = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {3.0, 0.0}, {1.5, 0.0}, {1.5, 1.0}};
    EXPECT_FALSE(turnsWithinHalfTurn(retrace));  // a reversal is a half turn
    EXPECT_TRUE(polylineCrossings(retrace, 0.5).empty());
    EXPECT_TRUE(turnsWithinHalfTurn({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {2.0, 1.0}}));
}

TEST(PolylineCrossings, SegmentsOfTwoLoopsCrossWhereTheyDo) {
    // Two unit squares, the second shifted by (0.5, 0.25): two crossings;
    // segments sharing a point (within one loop) are not compared.
    const Points points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.25}, {1.5, 0.25}, {1.5, 1.25}, {0.5, 1.25}};
    std::vector<std::array<std::uint32_t, 2>> segments;
    for (std::uint32_t loop = 0; loop < 2; ++loop) {
        for (std::uint32_t i = 0; i < 4; ++i) segments.push_back({4 * loop + i, 4 * loop + (i + 1) % 4});
    }
    const std::vector<SegmentCrossing> crossings = segmentCrossings(points, segments, 0.1);
    ASSERT_EQ(crossings.size(), 2u);
    EXPECT_EQ(crossings[0].first, 1u);   // x = 1 of the first square
    EXPECT_EQ(crossings[0].second, 4u);  // y = 0.25 of the second
    EXPECT_EQ(crossings[0].point, glm::dvec2(1.0, 0.25));
    EXPECT_EQ(crossings[1].first, 2u);   // y = 1 of the first
    EXPECT_EQ(crossings[1].second, 7u);  // x = 0.5 of the second
    EXPECT_EQ(crossings[1].point, glm::dvec2(0.5, 1.0));
    EXPECT_DOUBLE_EQ(crossings[1].alongFirst, 0.5);
    EXPECT_DOUBLE_EQ(crossings[1].alongSecond, 0.25);  // from (0.5, 1.25) down
}

}  // namespace
}  // namespace freecut::detail
