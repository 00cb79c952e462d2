#include "shadow_pass.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "shader_program.h"
#include "shaders.h"

namespace freecut::engine::gl {
namespace {

// The light's "up" is +y unless the light is nearly vertical (|dot| above
// this), where +z is used so lookAt stays well defined.
constexpr float kVerticalLightDot = 0.99f;

// Depth draws are pushed away from the light (glPolygonOffset factor,
// units) so lit surfaces do not shadow themselves (acne).
constexpr float kShadowSlopeOffset = 2.0f;
constexpr float kShadowConstantOffset = 4.0f;

}  // namespace

bool ShadowPass::init(std::string& error) {
    ProgramResult built = buildProgram(kShadowVertexShader, kShadowFragmentShader);
    if (!built.program) {
        error = "shadow program: " + built.log;
        return false;
    }
    program_ = built.program;
    return true;
}

ShadowPass::~ShadowPass() {
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteTextures(1, &depth_);
    glDeleteProgram(program_);
}

glm::mat4 ShadowPass::lightViewProjection(const DirectionalLight& light, const ShadowSettings& shadow) {
    const glm::vec3 direction = glm::normalize(light.direction);
    const glm::vec3 up = std::abs(direction.y) > kVerticalLightDot ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    const float r = shadow.radius;
    const glm::mat4 view = glm::lookAt(shadow.center - 2.0f * r * direction, shadow.center, up);
    return glm::ortho(-r, r, -r, r, 0.0f, 4.0f * r) * view;
}

void ShadowPass::begin(const ShadowSettings& shadow, const glm::mat4& lightViewProjection) {
    if (size_ != shadow.mapSize) {
        glDeleteFramebuffers(1, &framebuffer_);
        glDeleteTextures(1, &depth_);
        glGenTextures(1, &depth_);
        glBindTexture(GL_TEXTURE_2D, depth_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadow.mapSize, shadow.mapSize, 0, GL_DEPTH_COMPONENT,
                     GL_UNSIGNED_INT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        glGenFramebuffers(1, &framebuffer_);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_, 0);
        glDrawBuffer(GL_NONE);
        glReadBuffer(GL_NONE);
        size_ = shadow.mapSize;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, size_, size_);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kShadowSlopeOffset, kShadowConstantOffset);
    glUseProgram(program_);
    glUniformMatrix4fv(uniform(program_, "uLightViewProjection"), 1, GL_FALSE, glm::value_ptr(lightViewProjection));
}

void ShadowPass::setModel(const glm::mat4& world) const {
    glUniformMatrix4fv(uniform(program_, "uModel"), 1, GL_FALSE, glm::value_ptr(world));
}

void ShadowPass::end() const {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace freecut::engine::gl
