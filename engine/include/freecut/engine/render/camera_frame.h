#pragma once
// The renderer's camera is freecut::Camera, the very camera screen strokes
// are cut with (stroke.h), so what is drawn and what is cut line up pixel
// for pixel: pixel (0, 0) is the top-left corner of the viewport.

#include <glm/mat4x4.hpp>

#include "freecut/cut/stroke.h"
#include "freecut/engine/render/renderer.h"

namespace freecut::engine {

struct ClipRange {
    float nearPlane = 0.05f;  ///< metres in front of the eye (perspective), or of the eye plane (orthographic)
    float farPlane = 200.0f;  ///< metres
};

/// World -> eye (right-handed, looking down -z).
[[nodiscard]] glm::mat4 viewMatrix(const Camera& camera);
/// Eye -> clip, with the camera's aspect ratio (viewport x / y).
[[nodiscard]] glm::mat4 projectionMatrix(const Camera& camera, const ClipRange& clip = {});
/// A FrameSetup for `camera` with the default light and background; the
/// viewport is the camera's, rounded to whole pixels.
[[nodiscard]] FrameSetup frameSetupFor(const Camera& camera, const ClipRange& clip = {});

}  // namespace freecut::engine
