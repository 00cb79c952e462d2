#pragma once
// The camera the slice system and the renderer share: freecut::Camera (from
// modules/cut stroke.h: eye, target, up, projection, fov or ortho height,
// viewport in pixels) and its matrices. Pixels have their origin top-left, y
// down, and x in [0, width] spans the view exactly as buildRuledSurface maps
// stroke pixels, so a stroke drawn over a rendered object cuts what is seen.

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "freecut/cut/stroke.h"

namespace freecut::engine {

using CameraView = freecut::Camera;

/// World -> eye (glm::lookAt). Precondition: a valid camera (eye != target, up not along the view).
[[nodiscard]] glm::dmat4 viewMatrix(const CameraView& camera);
/// Eye -> clip (OpenGL convention, depth -1..1). near/far in metres, 0 < near < far.
[[nodiscard]] glm::dmat4 projectionMatrix(const CameraView& camera, double nearPlane, double farPlane);

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};  ///< unit
};

/// The view ray through a pixel (through the eye for perspective, parallel to
/// the view for orthographic with its origin on the plane through the eye).
[[nodiscard]] Ray pixelRay(const CameraView& camera, const glm::dvec2& pixel);

/// A world point's pixel position (x, y) and its distance in front of the eye
/// along the view direction (z; <= 0 behind the eye, where x and y mean nothing).
[[nodiscard]] glm::dvec3 worldToPixel(const CameraView& camera, const glm::dvec3& world);

}  // namespace freecut::engine
