#include "freecut/engine/render/camera_frame.h"

#include <glm/common.hpp>

namespace freecut::engine {

FrameSetup frameSetupFor(const CameraView& camera, const ClipRange& clip) {
    FrameSetup frame;
    frame.view = glm::mat4(viewMatrix(camera));
    frame.projection = glm::mat4(projectionMatrix(camera, clip.nearPlane, clip.farPlane));
    frame.viewport = glm::ivec2(glm::round(camera.viewport));
    return frame;
}

}  // namespace freecut::engine
