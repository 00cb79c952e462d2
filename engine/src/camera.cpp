#include "freecut/engine/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace freecut::engine {

namespace {

double aspect(const CameraView& camera) {
    return camera.viewport.x / camera.viewport.y;
}

double halfHeightAtUnitDistance(const CameraView& camera) {
    return std::tan(0.5 * glm::radians(camera.fovYDeg));
}

/// Normalised device coordinates of a pixel (x right, y up, -1..1).
glm::dvec2 pixelToNdc(const CameraView& camera, const glm::dvec2& pixel) {
    return {2.0 * pixel.x / camera.viewport.x - 1.0, 1.0 - 2.0 * pixel.y / camera.viewport.y};
}

}  // namespace

glm::dmat4 viewMatrix(const CameraView& camera) {
    return glm::lookAt(camera.eye, camera.target, camera.up);
}

glm::dmat4 projectionMatrix(const CameraView& camera, double nearPlane, double farPlane) {
    if (camera.projection == Projection::Perspective) {
        return glm::perspective(glm::radians(camera.fovYDeg), aspect(camera), nearPlane, farPlane);
    }
    const double halfHeight = 0.5 * camera.orthoHeight;
    const double halfWidth = halfHeight * aspect(camera);
    return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, nearPlane, farPlane);
}

Ray pixelRay(const CameraView& camera, const glm::dvec2& pixel) {
    const glm::dmat4 eyeToWorld = glm::inverse(viewMatrix(camera));
    const glm::dvec3 right(eyeToWorld[0]);
    const glm::dvec3 up(eyeToWorld[1]);
    const glm::dvec3 forward = -glm::dvec3(eyeToWorld[2]);
    const glm::dvec2 ndc = pixelToNdc(camera, pixel);
    if (camera.projection == Projection::Perspective) {
        const double halfHeight = halfHeightAtUnitDistance(camera);
        const glm::dvec3 through = forward + ndc.x * halfHeight * aspect(camera) * right + ndc.y * halfHeight * up;
        return {camera.eye, glm::normalize(through)};
    }
    const double halfHeight = 0.5 * camera.orthoHeight;
    return {camera.eye + ndc.x * halfHeight * aspect(camera) * right + ndc.y * halfHeight * up, forward};
}

glm::dvec3 worldToPixel(const CameraView& camera, const glm::dvec3& world) {
    const glm::dvec3 eyeSpace(viewMatrix(camera) * glm::dvec4(world, 1.0));
    const double depth = -eyeSpace.z;
    double halfHeight = 0.5 * camera.orthoHeight;
    glm::dvec2 planar(eyeSpace.x, eyeSpace.y);
    if (camera.projection == Projection::Perspective) {
        halfHeight = halfHeightAtUnitDistance(camera);
        if (depth > 0.0) planar /= depth;
    }
    const glm::dvec2 ndc(planar.x / (halfHeight * aspect(camera)), planar.y / halfHeight);
    return {(ndc.x + 1.0) * 0.5 * camera.viewport.x, (1.0 - ndc.y) * 0.5 * camera.viewport.y, depth};
}

}  // namespace freecut::engine
