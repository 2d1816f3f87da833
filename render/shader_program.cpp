#include "render/shader_program.h"

#include <stdexcept>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

namespace dovetail {
namespace {

GLuint compile(GLenum type, const char* source, const std::string& prelude) {
    // Insert the prelude after the first line, which holds #version.
    std::string text(source);
    size_t lineEnd = text.find('\n');
    text.insert(lineEnd + 1, prelude);
    GLuint shader = gl::CreateShader(type);
    const char* pointer = text.c_str();
    gl::ShaderSource(shader, 1, &pointer, nullptr);
    gl::CompileShader(shader);
    GLint ok = 0;
    gl::GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        gl::GetShaderInfoLog(shader, sizeof(log), nullptr, log);
        gl::DeleteShader(shader);
        throw std::runtime_error(std::string("shader compilation failed: ") + log);
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const char* vertexSource, const char* fragmentSource,
                             const std::string& prelude)
    : ShaderProgram(vertexSource, fragmentSource, prelude, prelude) {}

ShaderProgram::ShaderProgram(const char* vertexSource, const char* fragmentSource,
                             const std::string& vertexPrelude, const std::string& fragmentPrelude) {
    GLuint vertex = compile(GL_VERTEX_SHADER, vertexSource, vertexPrelude);
    GLuint fragment = compile(GL_FRAGMENT_SHADER, fragmentSource, fragmentPrelude);
    program_ = gl::CreateProgram();
    gl::AttachShader(program_, vertex);
    gl::AttachShader(program_, fragment);
    gl::LinkProgram(program_);
    gl::DeleteShader(vertex);
    gl::DeleteShader(fragment);
    GLint ok = 0;
    gl::GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        gl::GetProgramInfoLog(program_, sizeof(log), nullptr, log);
        throw std::runtime_error(std::string("shader linking failed: ") + log);
    }
}

ShaderProgram::~ShaderProgram() {
    if (program_) gl::DeleteProgram(program_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : program_(std::exchange(other.program_, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (program_) gl::DeleteProgram(program_);
        program_ = std::exchange(other.program_, 0);
    }
    return *this;
}

void setUniform(GLint location, const glm::mat4& m) { gl::UniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(m)); }
void setUniform(GLint location, const glm::vec2& v) { gl::Uniform2f(location, v.x, v.y); }
void setUniform(GLint location, float v) { gl::Uniform1f(location, v); }
void setUniform(GLint location, int v) { gl::Uniform1i(location, v); }

}  // namespace dovetail
