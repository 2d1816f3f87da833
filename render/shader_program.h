#pragma once
#include <string>

#include <glm/glm.hpp>

#include "render/gl_functions.h"

namespace dovetail {

// A linked vertex + fragment program. `prelude` goes right after #version
// (compile-time constants such as VOLUME_COUNT).
class ShaderProgram {
public:
    ShaderProgram() = default;
    ShaderProgram(const char* vertexSource, const char* fragmentSource, const std::string& prelude = "");
    // Separate preludes for the two stages.
    ShaderProgram(const char* vertexSource, const char* fragmentSource, const std::string& vertexPrelude,
                  const std::string& fragmentPrelude);
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    GLuint id() const { return program_; }
    void use() const { gl::UseProgram(program_); }
    GLint location(const char* name) const { return gl::GetUniformLocation(program_, name); }

private:
    GLuint program_ = 0;
};

void setUniform(GLint location, const glm::mat4& m);
void setUniform(GLint location, const glm::vec2& v);
void setUniform(GLint location, float v);
void setUniform(GLint location, int v);

}  // namespace dovetail
