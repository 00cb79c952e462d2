#include "freecut/engine/render/camera_frame.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace freecut::engine {

glm::mat4 viewMatrix(const Camera& camera) {
    return glm::mat4(glm::lookAt(camera.eye, camera.target, camera.up));
}

glm::mat4 projectionMatrix(const Camera& camera, const ClipRange& clip) {
    const double aspect = camera.viewport.x / camera.viewport.y;
    if (camera.projection == Projection::Perspective) {
        return glm::mat4(
            glm::perspective(glm::radians(camera.fovYDeg), aspect, double(clip.nearPlane), double(clip.farPlane)));
    }
    const double halfHeight = 0.5 * camera.orthoHeight;
    const double halfWidth = halfHeight * aspect;
    return glm::mat4(
        glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, double(clip.nearPlane), double(clip.farPlane)));
}

FrameSetup frameSetupFor(const Camera& camera, const ClipRange& clip) {
    FrameSetup frame;
    frame.view = viewMatrix(camera);
    frame.projection = projectionMatrix(camera, clip);
    frame.viewport = glm::ivec2(glm::round(camera.viewport));
    return frame;
}

}  // namespace freecut::engine
