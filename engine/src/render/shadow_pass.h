#pragma once
// The directional light's shadow map: a depth texture rendered from the
// light with an orthographic box around FrameSetup::shadow's sphere
// (internal to freecut_render).

#include <glm/mat4x4.hpp>
#include <string>

#include "freecut/engine/render/renderer.h"
#include "gl_api.h"

namespace freecut::engine::gl {

class ShadowPass {
public:
    /// Builds the depth-only program; false with `error` set on failure.
    bool init(std::string& error);
    ~ShadowPass();

    /// World -> light clip space for this frame's light and shadow sphere.
    [[nodiscard]] static glm::mat4 lightViewProjection(const DirectionalLight& light, const ShadowSettings& shadow);

    /// Binds the shadow framebuffer (made or resized to shadow.mapSize),
    /// clears it and selects the depth program with `lightViewProjection`.
    void begin(const ShadowSettings& shadow, const glm::mat4& lightViewProjection);
    /// Sets the model matrix of the next depth draw.
    void setModel(const glm::mat4& world) const;
    /// Unbinds the framebuffer; the depth texture is then `depthTexture()`.
    void end() const;
    [[nodiscard]] GLuint depthTexture() const { return depth_; }

private:
    GLuint program_ = 0;
    GLuint framebuffer_ = 0;
    GLuint depth_ = 0;
    int size_ = 0;
};

}  // namespace freecut::engine::gl
