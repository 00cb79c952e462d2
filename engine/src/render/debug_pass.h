#pragma once
// Draws a DebugDraw: world lines and points, translucent world triangles,
// then screen lines on top (internal to freecut_render).

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <string>

#include "freecut/engine/render/debug_draw.h"
#include "gl_api.h"

namespace freecut::engine::gl {

class DebugPass {
public:
    /// Builds the program and buffers; false with `error` set on failure.
    bool init(std::string& error);
    ~DebugPass();

    /// Returns the number of draw calls made.
    std::uint32_t draw(const DebugDraw& debug, const glm::mat4& viewProjection, const glm::ivec2& viewport);

private:
    void drawVertices(const std::vector<DebugVertex>& vertices, GLenum primitive, std::uint32_t& drawCalls);

    GLuint program_ = 0;
    GLuint vao_ = 0;
    GLuint vbo_ = 0;
};

}  // namespace freecut::engine::gl
