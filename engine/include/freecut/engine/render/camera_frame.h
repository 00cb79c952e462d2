#pragma once
// The renderer draws with the engine's camera (freecut/engine/camera.h: the
// very camera screen strokes are cut with), so what is drawn and what is cut
// line up pixel for pixel.

#include "freecut/engine/camera.h"
#include "freecut/engine/render/renderer.h"

namespace freecut::engine {

struct ClipRange {
    double nearPlane = 0.05;  ///< metres in front of the eye (> 0)
    double farPlane = 200.0;  ///< metres (> nearPlane)
};

/// A FrameSetup for `camera` (viewMatrix and projectionMatrix of camera.h)
/// with the default light and background; the viewport is the camera's,
/// rounded to whole pixels.
[[nodiscard]] FrameSetup frameSetupFor(const CameraView& camera, const ClipRange& clip = {});

}  // namespace freecut::engine
