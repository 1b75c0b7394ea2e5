#include "toon/raster/shader_program.hpp"

#include <vector>

#include <celray/error.hpp>

namespace celray::raster {

namespace {

std::string trimmedLog(std::vector<char> log) {
    std::string text(log.data());
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\0')) text.pop_back();
    return text.empty() ? "(the driver gave no log)" : text;
}

GLuint compile(const GlFunctions& gl, GLenum stage, const ShaderSource& source) {
    const GLuint shader = gl.CreateShader(stage);
    if (!shader) gl.check("glCreateShader");
    const char* text = source.text.c_str();
    const GLint length = GLint(source.text.size());
    gl.ShaderSource(shader, 1, &text, &length);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint size = 0;
        gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &size);
        std::vector<char> log(std::size_t(size > 0 ? size : 1) + 1, '\0');
        gl.GetShaderInfoLog(shader, GLsizei(log.size() - 1), nullptr, log.data());
        gl.DeleteShader(shader);
        throw fileError(source.name, "GLSL compile error:\n" + trimmedLog(std::move(log)));
    }
    gl.check("glCompileShader");
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, const ShaderSource& vertex, const ShaderSource& fragment)
    : gl_(gl), name_(vertex.name + " + " + fragment.name) {
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex);
    GLuint fs = 0;
    try {
        fs = compile(gl, GL_FRAGMENT_SHADER, fragment);
    } catch (...) {
        gl.DeleteShader(vs);
        throw;
    }
    program_ = gl.CreateProgram();
    gl.AttachShader(program_, vs);
    gl.AttachShader(program_, fs);
    gl.BindAttribLocation(program_, kPositionLocation, "vertexPosition");
    gl.BindAttribLocation(program_, kNormalLocation, "vertexNormal");
    gl.BindFragDataLocation(program_, 0, "fragColor");  // an explicit layout(location) in the shader wins
    gl.LinkProgram(program_);
    gl.DetachShader(program_, vs);
    gl.DetachShader(program_, fs);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint size = 0;
        gl.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &size);
        std::vector<char> log(std::size_t(size > 0 ? size : 1) + 1, '\0');
        gl.GetProgramInfoLog(program_, GLsizei(log.size() - 1), nullptr, log.data());
        gl.DeleteProgram(program_);
        program_ = 0;
        throw Error(name_ + ": GLSL link error:\n" + trimmedLog(std::move(log)));
    }
    try {
        gl.check("glLinkProgram");
    } catch (...) {
        gl.DeleteProgram(program_);
        throw;
    }
}

ShaderProgram::~ShaderProgram() {
    if (program_) gl_.DeleteProgram(program_);
}

}  // namespace celray::raster
