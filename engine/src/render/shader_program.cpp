#include "shader_program.h"

#include <vector>

namespace freecut::engine::gl {
namespace {

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    return log.data();
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    return log.data();
}

GLuint compile(GLenum stage, const char* source, std::string& log) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    log = std::string(stage == GL_VERTEX_SHADER ? "vertex shader: " : "fragment shader: ") + shaderLog(shader);
    glDeleteShader(shader);
    return 0;
}

}  // namespace

ProgramResult buildProgram(const char* vertexSource, const char* fragmentSource) {
    ProgramResult result;
    const GLuint vertex = compile(GL_VERTEX_SHADER, vertexSource, result.log);
    const GLuint fragment = vertex ? compile(GL_FRAGMENT_SHADER, fragmentSource, result.log) : 0;
    if (!vertex || !fragment) {
        glDeleteShader(vertex);
        return result;
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    glDeleteShader(vertex);
    glDeleteShader(fragment);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        result.log = "link: " + programLog(program);
        glDeleteProgram(program);
        return result;
    }
    result.program = program;
    return result;
}

}  // namespace freecut::engine::gl
