#pragma once
// One raster frame of the same scene through the raster version (toon/raster: the seed's GLSL in a
// headless EGL context, Mesa's llvmpipe on a machine without a GPU), timed as the bench times a
// traced frame.
#include <string>

#include <celray/scene.hpp>

namespace celray::bench {

struct RasterTiming {
    bool available = false;
    std::string reason;     // why not, when not available
    std::string device;     // GL_RENDERER, version, EGL platform
    double setupSeconds = 0.0;         // context, shader compile, mesh upload (once)
    double frameSeconds = 0.0;         // median of draw + glFinish + read back
    double frameMinSeconds = 0.0;
};

// Draws one warm-up frame, then `repeat` timed ones. Never throws: a missing or failing OpenGL
// leaves available = false with the reason.
RasterTiming timeRasterFrame(const Scene& scene, int repeat);

}  // namespace celray::bench
