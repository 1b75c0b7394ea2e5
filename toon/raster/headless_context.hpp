#pragma once
// A headless OpenGL 3.3 core context: no window, no X server. Two EGL routes:
//  - the EGL device platform (EGL_EXT_platform_device) on a GPU whose driver exposes one;
//  - Mesa's surfaceless platform (EGL_MESA_platform_surfaceless), which on a machine without a
//    GPU is the llvmpipe software rasteriser.
// Rendering goes to framebuffer objects, so no EGL surface is needed (EGL_KHR_surfaceless_context;
// a 1x1 pbuffer is the fallback where that extension is missing).
#include <string>

#include <celray/raster.hpp>
#include "toon/raster/gl_functions.hpp"

namespace celray::raster {

class HeadlessContext {
public:
    // Throws Error("opengl: no headless OpenGL 3.3 core context (<each route tried>: <call>: <EGL code>)").
    explicit HeadlessContext(GlPlatform platform = GlPlatform::Auto);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    // The context is current on the thread that created it; call this before using it on another.
    void makeCurrent() const;

    const GlFunctions& gl() const { return gl_; }
    const std::string& platform() const { return platform_; }  // "surfaceless" or "device 0"
    const std::string& renderer() const { return renderer_; }  // GL_RENDERER
    const std::string& version() const { return version_; }    // GL_VERSION
    std::string description() const { return renderer_ + ", OpenGL " + version_ + ", EGL " + platform_; }

private:
    void release();

    void* display_ = nullptr;  // EGLDisplay
    void* context_ = nullptr;  // EGLContext
    void* surface_ = nullptr;  // EGLSurface, only the pbuffer fallback
    GlFunctions gl_;
    std::string platform_, renderer_, version_;
};

}  // namespace celray::raster
