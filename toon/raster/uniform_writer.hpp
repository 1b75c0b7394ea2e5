#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "toon/raster/gl_functions.hpp"
#include "toon/raster/shader_program.hpp"

namespace celray::raster {

// Uniform setters that skip what the program does not use (the seed's phong.frag, for one, never
// reads specularColor) but report a type mismatch in a user's shader as the GL error it is.
class UniformWriter {
public:
    UniformWriter(const GlFunctions& gl, const ShaderProgram& program) : gl_(gl), program_(program) {}
    void set(const char* name, float v) const { if (GLint l = at(name); l >= 0) { gl_.Uniform1f(l, v); check(name); } }
    void set(const char* name, int v) const { if (GLint l = at(name); l >= 0) { gl_.Uniform1i(l, v); check(name); } }
    void set(const char* name, unsigned v) const { if (GLint l = at(name); l >= 0) { gl_.Uniform1ui(l, v); check(name); } }
    void set(const char* name, const glm::vec3& v) const { if (GLint l = at(name); l >= 0) { gl_.Uniform3fv(l, 1, glm::value_ptr(v)); check(name); } }
    void set(const char* name, const glm::vec4& v) const { if (GLint l = at(name); l >= 0) { gl_.Uniform4fv(l, 1, glm::value_ptr(v)); check(name); } }
    void set(const char* name, const glm::mat4& m) const {
        if (GLint l = at(name); l >= 0) { gl_.UniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(m)); check(name); }
    }

    // Arrays element by element: "name[i]" has a location of its own in every GL 3.3 driver.
    template <class T>
    void setArray(const char* name, const std::vector<T>& values) const {
        for (std::size_t i = 0; i < values.size(); ++i) set((std::string(name) + "[" + std::to_string(i) + "]").c_str(), values[i]);
    }
    bool has(const char* name) const { return at(name) >= 0; }

private:
    GLint at(const char* name) const { return program_.uniform(name); }
    void check(const char* name) const { gl_.check((std::string("glUniform(") + name + ") in " + program_.name()).c_str()); }
    const GlFunctions& gl_;
    const ShaderProgram& program_;
};

}  // namespace celray::raster
