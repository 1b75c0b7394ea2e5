#pragma once
// The raster version of a scene: the seed's GLSL program drawn by OpenGL 3.3 core in a headless
// EGL context. It consumes the same Scene as the tracer (meshes, vertex normals, model matrices,
// Camera::view() and Camera::projection()), so only the step "rays -> hit" differs.
//
// Usage (one raster frame, e.g. to time it):
//     celray::raster::RasterRenderer raster(scene);       // context, shaders, mesh upload
//     celray::raster::RasterFrame frame = raster.render(); // draw + glFinish + glReadPixels
//     // frame.image: RGB8, top row first; frame.drawSeconds / frame.readSeconds
//
// A renderer and its GL context belong to the thread that created it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <celray/raster.hpp>
#include <celray/image.hpp>
#include <celray/scene.hpp>

namespace celray::raster {

struct RasterFrame {
    Image8 image;               // RGB, top row first, as glReadPixels of the RGBA8 target gives it
    double drawSeconds = 0.0;   // clear, one draw per object, glFinish
    double readSeconds = 0.0;   // multisample resolve (if any), glReadPixels, row flip
};

// Per pixel of the probe pass, top row first.
struct RasterProbe {
    int width = 0, height = 0;
    std::vector<float> intensity;              // max(0, N.L) as the fragment shader computes it
    std::vector<float> facing;                 // max(0, N.V)
    std::vector<float> depth;                  // gl_FragCoord.z, before the 24-bit buffer rounds it; 1 for background
    std::vector<std::uint32_t> object;         // index into Scene::objects, kNoHit for background
    std::vector<std::uint32_t> primitive;      // triangle index within the object's mesh, kNoHit for background
    double seconds = 0.0;
};

struct RasterSetup {
    double contextSeconds = 0.0;  // EGL display and context
    double compileSeconds = 0.0;  // GLSL compile and link
    double uploadSeconds = 0.0;   // vertex and index buffers, framebuffer objects
    std::string colorProgram;     // e.g. "built-in phong.vert + built-in phong.frag"
    std::string probeProgram;
    std::vector<std::string> notes;  // things a user should know (a probe fallback, clamped samples)
};

class RasterRenderer {
public:
    // Throws Error on EGL/GL failure (naming the call and its code) or on a shader that does not
    // compile or link (with the driver's log). The scene must be valid (validateScene).
    explicit RasterRenderer(const Scene& scene, const RasterOptions& options = {});
    ~RasterRenderer();
    RasterRenderer(const RasterRenderer&) = delete;
    RasterRenderer& operator=(const RasterRenderer&) = delete;

    // One frame at scene.image's size, scene.image.samples^2 MSAA samples (clamped to GL_MAX_SAMPLES).
    RasterFrame render();

    // The auxiliary pass (needs RasterOptions::probe): same vertex shader, single-sampled.
    RasterProbe renderProbe();

    const RasterSetup& setup() const;
    std::string deviceDescription() const;  // GL_RENDERER, GL_VERSION and the EGL platform

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace celray::raster
