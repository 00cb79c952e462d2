#pragma once
// The demo's camera: orbits a target point (right-drag), zooms (wheel).

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/engine/camera.h"

namespace freecut::demo {

struct OrbitCamera {
    glm::dvec3 target{-0.6, 0.95,
                      0.0};  ///< metres, the point looked at (left of the table's centre: the overlay covers the left)
    double yawDeg = 0.0;     ///< around +y; 0 looks from +z
    double pitchDeg = 24.0;  ///< above the horizon, degrees
    double distance = 4.0;   ///< metres from the target
    double fovYDeg = 45.0;   ///< vertical field of view, degrees
};

inline constexpr double kOrbitDegreesPerPixel = 0.3;  ///< right-drag sensitivity
inline constexpr double kZoomPerWheelStep = 0.9;      ///< distance factor per wheel step (towards the target)
inline constexpr double kMinPitchDeg = -10.0;         ///< a little below the table top
inline constexpr double kMaxPitchDeg = 85.0;          ///< short of the pole, where "up" would flip
inline constexpr double kMinDistance = 1.0;           ///< metres
inline constexpr double kMaxDistance = 20.0;          ///< metres

/// Turns the camera by a mouse drag (pixels), clamping the pitch.
void orbit(OrbitCamera& camera, const glm::dvec2& dragPx);
/// Moves towards the target by `steps` wheel steps (negative: away), clamped.
void zoom(OrbitCamera& camera, double steps);
/// The engine camera (perspective) for a viewport of `viewportPx`.
[[nodiscard]] engine::CameraView cameraView(const OrbitCamera& camera, const glm::dvec2& viewportPx);

}  // namespace freecut::demo
