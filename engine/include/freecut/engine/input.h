#pragma once
// Input as plain data (the window layer fills it; nothing here knows GLFW)
// and the stroke recorder that turns a drag into a freecut::Stroke.

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <optional>
#include <vector>

#include "freecut/cut/stroke.h"
#include "freecut/engine/camera.h"

namespace freecut::engine {

enum class MouseButton : std::uint8_t { Left = 0, Right = 1, Middle = 2 };
inline constexpr std::size_t kMouseButtonCount = 3;
/// Key slots: GLFW's key codes (GLFW_KEY_LAST = 348) index them directly.
inline constexpr std::size_t kKeyCount = 512;

struct InputState {
    glm::dvec2 cursor{0.0};                                 ///< pixels, origin top-left, y down
    std::array<bool, kMouseButtonCount> buttons{};          ///< held now
    std::array<bool, kMouseButtonCount> previousButtons{};  ///< held at the previous frame
    std::array<bool, kKeyCount> keys{};                     ///< held now, by key code
    std::array<bool, kKeyCount> previousKeys{};             ///< held at the previous frame
    double scroll = 0.0;                                    ///< wheel steps this frame (+ away from the user)
};

/// Start of a frame, before new events are written: now becomes previous, scroll is cleared.
void beginInputFrame(InputState& input);

[[nodiscard]] bool held(const InputState& input, MouseButton button);
[[nodiscard]] bool pressed(const InputState& input, MouseButton button);   ///< went down this frame
[[nodiscard]] bool released(const InputState& input, MouseButton button);  ///< went up this frame
/// Key codes outside [0, kKeyCount) are never held.
[[nodiscard]] bool keyHeld(const InputState& input, int key);
[[nodiscard]] bool keyPressed(const InputState& input, int key);

struct StrokeRecorderOptions {
    MouseButton button = MouseButton::Left;  ///< the button that draws
    StrokeMode mode = StrokeMode::Freeform;  ///< Line: only the drag's ends count
    double minPointSpacingPx = 4.0;          ///< a new point once the cursor moved this far, pixels
    double minStrokeLengthPx = 12.0;         ///< shorter drags are clicks, not strokes, pixels
    double tolerancePx = 1.0;                ///< fitting tolerance put into the stroke, pixels
    std::size_t maxPoints = 4096;            ///< later points of a very long drag replace the last one
};

struct StrokeRecorder {
    StrokeRecorderOptions options;
    bool recording = false;
    std::vector<glm::dvec2> points;  ///< the drag so far (line mode: its start and the cursor), for overlays
    double lengthPx = 0.0;           ///< path length so far, pixels
};

/// Call once per frame. Pressing the button starts a drag; while held the
/// cursor's path is sampled; releasing it returns the finished screen stroke
/// with `camera`, or nothing when the drag was shorter than minStrokeLengthPx.
[[nodiscard]] std::optional<Stroke> recordStroke(StrokeRecorder& recorder, const InputState& input,
                                                 const CameraView& camera);

/// Drops the drag in progress (e.g. on Escape).
void cancelStroke(StrokeRecorder& recorder);

}  // namespace freecut::engine
