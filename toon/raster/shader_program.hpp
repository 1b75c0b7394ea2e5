#pragma once
// One linked GLSL program. Compile and link failures throw Error with the driver's log, so a
// user's shader error reads like a compiler's.
#include <string>

#include "toon/raster/gl_functions.hpp"
#include "toon/raster/shader_sources.hpp"

namespace celray::raster {

// Attribute locations bound before linking, so one vertex array layout serves every program
// (a shader's own layout(location = N) still wins; the renderer asks the program after linking).
constexpr GLuint kPositionLocation = 0;
constexpr GLuint kNormalLocation = 1;

class ShaderProgram {
public:
    // Throws Error("<file>: GLSL compile error:\n<log>") or Error("<vertex> + <fragment>: GLSL link error:\n<log>").
    ShaderProgram(const GlFunctions& gl, const ShaderSource& vertex, const ShaderSource& fragment);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    GLuint id() const { return program_; }
    // -1 when the program has no such active uniform or input (unused ones are optimised away).
    GLint uniform(const char* name) const { return gl_.GetUniformLocation(program_, name); }
    GLint attribute(const char* name) const { return gl_.GetAttribLocation(program_, name); }
    const std::string& name() const { return name_; }

private:
    const GlFunctions& gl_;
    GLuint program_ = 0;
    std::string name_;
};

}  // namespace celray::raster
