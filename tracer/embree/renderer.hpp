#pragma once
// The tracer's own entry points beneath celray::render(): renders into a Framebuffer, which also
// holds the per-pixel records the comparison needs, and the tile order the determinism tests vary.
#include <celray/scene.hpp>
#include <celray/trace.hpp>
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/passes/aov_samples.hpp"

namespace celray {

enum class TileOrder {
    Rows,       // row by row, as the scheduler hands tiles out
    Scrambled,  // a fixed permutation: the image must not change (determinism tests)
};

struct FramebufferOptions {
    bool keepRecords = false;  // fill Framebuffer::records (comparison tools need them)
    TileOrder order = TileOrder::Rows;
    // When set, the samples the render passes are made of (aov_samples.hpp; allocated by the
    // caller for the scene's size and samples), and the line planes are kept.
    AovSamples* aovs = nullptr;
};

// Throws Error("render interrupted") if cancelled.
Framebuffer renderFramebuffer(const Scene& scene, const TraceScene& traced, const RenderOptions& options,
                              const FramebufferOptions& framebufferOptions = {}, RenderStats* stats = nullptr);

// The same render into a framebuffer the caller keeps (frames of an animation, the bench): it is
// reallocated only when its size or record setting differs, and every pixel is overwritten.
void renderInto(const Scene& scene, const TraceScene& traced, const RenderOptions& options, Framebuffer& framebuffer,
                const FramebufferOptions& framebufferOptions = {}, RenderStats* stats = nullptr);

}  // namespace celray
