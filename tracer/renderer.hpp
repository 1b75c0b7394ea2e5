#pragma once
// The toon render: primary rays in 16-wide packets over 8x8 tiles scheduled by TBB, the seed's
// shading per hit, optional shadow rays in packets. Every pixel depends only on its own rays, so
// the image is identical for any thread count and tile order.
#include <atomic>
#include <functional>

#include "tracer/framebuffer.hpp"
#include "tracer/scene/scene.hpp"
#include "tracer/trace_scene.hpp"

namespace celray {

struct RenderOptions {
    bool shadows = false;
    bool keepRecords = false;      // fill Framebuffer::records (comparison tools need them)
    bool clampSamples = true;      // clamp each sample to [0,1] before averaging (8-bit outputs)
    int threads = 0;               // 0: all cores
    bool shuffleTiles = false;     // process tiles in a scrambled order (determinism tests)
    std::function<void(double)> progress;         // fraction done, called from worker threads, serialised
    const std::atomic<bool>* cancel = nullptr;    // when set to true the render stops and throws
};

struct RenderStats {
    double seconds = 0.0;
    std::size_t primaryRays = 0;
    std::size_t shadowRays = 0;
};

// Throws Error("render interrupted") if cancelled.
Framebuffer render(const Scene& scene, const TraceScene& traced, const RenderOptions& options, RenderStats* stats = nullptr);

// The same render into a framebuffer the caller keeps (frames of an animation, the bench): it is
// reallocated only when its size or record setting differs, and every pixel is overwritten.
void renderInto(const Scene& scene, const TraceScene& traced, const RenderOptions& options, Framebuffer& framebuffer,
                RenderStats* stats = nullptr);

}  // namespace celray
