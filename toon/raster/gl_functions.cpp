#include "toon/raster/gl_functions.hpp"

#include <cstdio>
#include <string>

#include <EGL/egl.h>

#include <celray/error.hpp>
#include "toon/raster/egl_library.hpp"

namespace celray::raster {

const char* glErrorName(GLenum code) {
    switch (code) {
        case GL_NO_ERROR: return "GL_NO_ERROR";
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
        case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
        default: return "unknown GL error";
    }
}

void GlFunctions::load() {
#define CELRAY_GL_LOAD(type, name)                                                            \
    name = reinterpret_cast<type>(egl().GetProcAddress("gl" #name));                             \
    if (!name) throw Error("opengl: gl" #name " is not provided by the driver (OpenGL 3.3 core is needed)");
    CELRAY_GL_FUNCTIONS(CELRAY_GL_LOAD)
#undef CELRAY_GL_LOAD
}

void GlFunctions::check(const char* call) const {
    const GLenum first = GetError();
    if (first == GL_NO_ERROR) return;
    // The error flags are sticky per kind; clear them so the next check reports only new errors.
    for (int i = 0; i < 16 && GetError() != GL_NO_ERROR; ++i) {
    }
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", unsigned(first));
    throw Error(std::string("opengl: ") + call + ": " + glErrorName(first) + " (" + code + ")");
}

}  // namespace celray::raster
