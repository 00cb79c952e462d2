// Input as plain data and the stroke recorder: a drag becomes a screen stroke
// with the camera, clicks do not, line mode keeps the ends.

#include <gtest/gtest.h>

#include "freecut/engine/input.h"

namespace freecut::engine {
namespace {

/// One frame: the cursor moves, the button is held or not.
void frame(InputState& input, glm::dvec2 cursor, bool down) {
    beginInputFrame(input);
    input.cursor = cursor;
    input.buttons[static_cast<std::size_t>(MouseButton::Left)] = down;
}

CameraView camera() {
    CameraView c;
    c.eye = {0.0, 1.0, 3.0};
    c.target = {0.0, 1.0, 0.0};
    return c;
}

TEST(Input, EdgesAreSeenForOneFrame) {
    InputState input;
    frame(input, {0, 0}, true);
    EXPECT_TRUE(pressed(input, MouseButton::Left));
    frame(input, {0, 0}, true);
    EXPECT_FALSE(pressed(input, MouseButton::Left));
    EXPECT_TRUE(held(input, MouseButton::Left));
    frame(input, {0, 0}, false);
    EXPECT_TRUE(released(input, MouseButton::Left));
    beginInputFrame(input);
    input.keys[65] = true;
    EXPECT_TRUE(keyPressed(input, 65));
    EXPECT_FALSE(keyHeld(input, -1));
    EXPECT_FALSE(keyHeld(input, 100000));
}

TEST(Input, ADragBecomesAScreenStrokeWithTheCamera) {
    InputState input;
    StrokeRecorder recorder;
    EXPECT_FALSE(recordStroke(recorder, input, camera()));
    frame(input, {100, 300}, true);
    EXPECT_FALSE(recordStroke(recorder, input, camera()));
    EXPECT_TRUE(recorder.recording);
    for (int i = 1; i <= 50; ++i) {
        frame(input, {100.0 + 10.0 * i, 300.0 + (i % 2)}, true);
        EXPECT_FALSE(recordStroke(recorder, input, camera()));
    }
    frame(input, {603, 301}, false);
    const std::optional<Stroke> stroke = recordStroke(recorder, input, camera());
    ASSERT_TRUE(stroke.has_value());
    EXPECT_EQ(stroke->kind, Stroke::Kind::Screen);
    EXPECT_EQ(stroke->screen.camera.eye, camera().eye);
    EXPECT_EQ(stroke->screen.points.front(), glm::dvec2(100, 300));
    EXPECT_EQ(stroke->screen.points.back(), glm::dvec2(603, 301));
    EXPECT_EQ(stroke->screen.points.size(), 52u);
    EXPECT_FALSE(recorder.recording);
    EXPECT_TRUE(recorder.points.empty());
}

TEST(Input, ClicksAndCancelledDragsMakeNoStroke) {
    InputState input;
    StrokeRecorder recorder;
    frame(input, {100, 300}, true);
    (void)recordStroke(recorder, input, camera());
    frame(input, {103, 301}, false);
    EXPECT_FALSE(recordStroke(recorder, input, camera())) << "a click";
    frame(input, {100, 300}, true);
    (void)recordStroke(recorder, input, camera());
    frame(input, {400, 300}, true);
    (void)recordStroke(recorder, input, camera());
    cancelStroke(recorder);
    frame(input, {500, 300}, false);
    EXPECT_FALSE(recordStroke(recorder, input, camera())) << "cancelled";
}

TEST(Input, LineModeKeepsOnlyTheEnds) {
    InputState input;
    StrokeRecorder recorder;
    recorder.options.mode = StrokeMode::Line;
    frame(input, {100, 100}, true);
    (void)recordStroke(recorder, input, camera());
    for (int i = 1; i < 20; ++i) {
        frame(input, {100.0 + 20.0 * i, 100.0 + 50.0 * (i % 3)}, true);
        (void)recordStroke(recorder, input, camera());
        EXPECT_EQ(recorder.points.size(), 2u);
    }
    frame(input, {700, 400}, false);
    const std::optional<Stroke> stroke = recordStroke(recorder, input, camera());
    ASSERT_TRUE(stroke.has_value());
    EXPECT_EQ(stroke->screen.mode, StrokeMode::Line);
    ASSERT_EQ(stroke->screen.points.size(), 2u);
    EXPECT_EQ(stroke->screen.points[1], glm::dvec2(700, 400));
}

}  // namespace
}  // namespace freecut::engine
