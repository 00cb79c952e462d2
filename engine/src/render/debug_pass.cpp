#include "debug_pass.h"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "shader_program.h"
#include "shaders.h"

namespace freecut::engine::gl {

bool DebugPass::init(std::string& error) {
    ProgramResult built = buildProgram(kDebugVertexShader, kDebugFragmentShader);
    if (!built.program) {
        error = "debug program: " + built.log;
        return false;
    }
    program_ = built.program;
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    constexpr auto stride = static_cast<GLsizei>(sizeof(DebugVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DebugVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DebugVertex, color)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(DebugVertex, size)));
    glBindVertexArray(0);
    return true;
}

DebugPass::~DebugPass() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgram(program_);
}

void DebugPass::drawVertices(const std::vector<DebugVertex>& vertices, GLenum primitive, std::uint32_t& drawCalls) {
    if (vertices.empty()) return;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(DebugVertex)), vertices.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(primitive, 0, static_cast<GLsizei>(vertices.size()));
    ++drawCalls;
}

std::uint32_t DebugPass::draw(const DebugDraw& debug, const glm::mat4& viewProjection, const glm::ivec2& viewport) {
    std::uint32_t drawCalls = 0;
    if (debug.empty()) return drawCalls;
    glUseProgram(program_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glUniformMatrix4fv(uniform(program_, "uViewProjection"), 1, GL_FALSE, glm::value_ptr(viewProjection));
    glUniform2f(uniform(program_, "uViewport"), static_cast<float>(viewport.x), static_cast<float>(viewport.y));
    glUniform1i(uniform(program_, "uScreen"), 0);
    glUniform1i(uniform(program_, "uRoundPoints"), 0);
    glLineWidth(debug.lineWidth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    drawVertices(debug.lines, GL_LINES, drawCalls);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glUniform1i(uniform(program_, "uRoundPoints"), 1);
    drawVertices(debug.points, GL_POINTS, drawCalls);
    glUniform1i(uniform(program_, "uRoundPoints"), 0);
    glDepthMask(GL_FALSE);
    drawVertices(debug.triangles, GL_TRIANGLES, drawCalls);
    glDisable(GL_DEPTH_TEST);
    glUniform1i(uniform(program_, "uScreen"), 1);
    drawVertices(debug.screenLines, GL_LINES, drawCalls);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glBindVertexArray(0);
    return drawCalls;
}

}  // namespace freecut::engine::gl
