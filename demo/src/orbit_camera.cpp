#include "orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace freecut::demo {

void orbit(OrbitCamera& camera, const glm::dvec2& dragPx) {
    camera.yawDeg -= dragPx.x * kOrbitDegreesPerPixel;
    camera.pitchDeg = std::clamp(camera.pitchDeg + dragPx.y * kOrbitDegreesPerPixel, kMinPitchDeg, kMaxPitchDeg);
}

void zoom(OrbitCamera& camera, double steps) {
    camera.distance = std::clamp(camera.distance * std::pow(kZoomPerWheelStep, steps), kMinDistance, kMaxDistance);
}

engine::CameraView cameraView(const OrbitCamera& camera, const glm::dvec2& viewportPx) {
    const double yaw = glm::radians(camera.yawDeg);
    const double pitch = glm::radians(camera.pitchDeg);
    const glm::dvec3 offset(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
    engine::CameraView view;
    view.eye = camera.target + camera.distance * offset;
    view.target = camera.target;
    view.up = glm::dvec3(0.0, 1.0, 0.0);
    view.projection = Projection::Perspective;
    view.fovYDeg = camera.fovYDeg;
    view.viewport = viewportPx;
    return view;
}

}  // namespace freecut::demo
