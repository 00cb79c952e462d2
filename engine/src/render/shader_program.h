#pragma once
// Compiling and linking one GLSL 330 program (internal to freecut_render).

#include <string>

#include "gl_api.h"

namespace freecut::engine::gl {

struct ProgramResult {
    GLuint program = 0;  ///< 0 on failure
    std::string log;     ///< compiler or linker log on failure
};

/// Compiles both stages and links them. Precondition: a current GL context.
[[nodiscard]] ProgramResult buildProgram(const char* vertexSource, const char* fragmentSource);

/// The location of a uniform by name (-1 when the linker removed it, which GL ignores).
[[nodiscard]] inline GLint uniform(GLuint program, const char* name) {
    return glGetUniformLocation(program, name);
}

}  // namespace freecut::engine::gl
