// DebugDraw is plain data: what each call appends.
#include <gtest/gtest.h>

#include "freecut/engine/render/debug_draw.h"

namespace freecut::engine {
namespace {

TEST(DebugDraw, PolylinesBecomeSegmentPairs) {
    DebugDraw debug;
    const glm::vec4 red{1.0f, 0.0f, 0.0f, 1.0f};
    debug.polyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, red);
    EXPECT_EQ(debug.lines.size(), 4u);
    debug.polyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, red, true);
    EXPECT_EQ(debug.lines.size(), 10u);
    EXPECT_EQ(debug.lines.back().position, glm::vec3(0.0f));
    debug.screenPolyline({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, red);
    EXPECT_EQ(debug.screenLines.size(), 6u);
}

TEST(DebugDraw, TooShortPolylinesAddNothingAndClearEmpties) {
    DebugDraw debug;
    debug.polyline({{0, 0, 0}}, glm::vec4(1.0f), true);
    debug.screenPolyline({{5, 5}}, glm::vec4(1.0f));
    EXPECT_TRUE(debug.empty());
    debug.point({0, 0, 0}, glm::vec4(1.0f), 9.0f);
    debug.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1, 0.5f});
    EXPECT_EQ(debug.points.front().size, 9.0f);
    EXPECT_EQ(debug.triangles.size(), 3u);
    EXPECT_FALSE(debug.empty());
    debug.clear();
    EXPECT_TRUE(debug.empty());
}

}  // namespace
}  // namespace freecut::engine
