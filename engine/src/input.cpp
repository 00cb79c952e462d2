#include "freecut/engine/input.h"

#include <glm/geometric.hpp>

namespace freecut::engine {

void beginInputFrame(InputState& input) {
    input.previousButtons = input.buttons;
    input.previousKeys = input.keys;
    input.scroll = 0.0;
}

bool held(const InputState& input, MouseButton button) {
    return input.buttons[static_cast<std::size_t>(button)];
}

bool pressed(const InputState& input, MouseButton button) {
    const auto b = static_cast<std::size_t>(button);
    return input.buttons[b] && !input.previousButtons[b];
}

bool released(const InputState& input, MouseButton button) {
    const auto b = static_cast<std::size_t>(button);
    return !input.buttons[b] && input.previousButtons[b];
}

bool keyHeld(const InputState& input, int key) {
    return key >= 0 && static_cast<std::size_t>(key) < kKeyCount && input.keys[static_cast<std::size_t>(key)];
}

bool keyPressed(const InputState& input, int key) {
    return keyHeld(input, key) && !input.previousKeys[static_cast<std::size_t>(key)];
}

namespace {

void follow(StrokeRecorder& recorder, const glm::dvec2& cursor) {
    std::vector<glm::dvec2>& points = recorder.points;
    if (recorder.options.mode == StrokeMode::Line) {
        points.resize(1);
        points.push_back(cursor);
        recorder.lengthPx = glm::distance(points.front(), cursor);
        return;
    }
    const double step = glm::distance(points.back(), cursor);
    if (step < recorder.options.minPointSpacingPx) return;
    recorder.lengthPx += step;
    if (points.size() >= recorder.options.maxPoints) points.pop_back();
    points.push_back(cursor);
}

}  // namespace

std::optional<Stroke> recordStroke(StrokeRecorder& recorder, const InputState& input, const CameraView& camera) {
    const MouseButton button = recorder.options.button;
    if (!recorder.recording) {
        if (!pressed(input, button)) return std::nullopt;
        recorder.recording = true;
        recorder.points = {input.cursor};
        recorder.lengthPx = 0.0;
        return std::nullopt;
    }
    if (held(input, button)) {
        follow(recorder, input.cursor);
        return std::nullopt;
    }
    // Released: the last cursor position ends the stroke even when closer than the spacing.
    if (recorder.options.mode == StrokeMode::Line) {
        follow(recorder, input.cursor);
    } else if (recorder.points.back() != input.cursor) {
        recorder.lengthPx += glm::distance(recorder.points.back(), input.cursor);
        recorder.points.push_back(input.cursor);
    }
    std::optional<Stroke> stroke;
    if (recorder.lengthPx >= recorder.options.minStrokeLengthPx) {
        stroke.emplace();
        stroke->kind = Stroke::Kind::Screen;
        stroke->screen.camera = camera;
        stroke->screen.points = recorder.points;
        stroke->screen.mode = recorder.options.mode;
        stroke->screen.tolerancePx = recorder.options.tolerancePx;
    }
    cancelStroke(recorder);
    return stroke;
}

void cancelStroke(StrokeRecorder& recorder) {
    recorder.recording = false;
    recorder.points.clear();
    recorder.lengthPx = 0.0;
}

}  // namespace freecut::engine
