#pragma once
// Private to tracer/embree: feature lines drawn from rays, after the toon shading, at a constant
// width in pixels.
//
// The method, chosen for cost that grows with the length of the lines and not with their width:
// 1. The surfaces seen through a grid of points (the pixel centres at quality 1, whose primary
//    hits the renderer has already traced; a grid of pixel/quality spacing otherwise).
// 2. Between every two neighbouring grid points whose surfaces differ by a feature (another
//    object or the background, a crease, a depth jump, a material boundary) the exact crossing is
//    found by bisection with extra rays, to 1/64 of the grid spacing. Two points on triangles of
//    one object first meet a quick test over whole rows (line_row_surfaces.hpp), which rules out
//    most such pairs without the exact test and never one the exact test would draw a line for.
//    Strokes (the crossings chained as step 3 joins them) shorter than their style's minLength
//    are dropped (line_strokes.hpp).
// 3. The crossings of each grid cell are joined into segments (a marching-squares contour), and
//    every pixel's coverage is the exact box-filtered coverage of a band of the style's width
//    around its nearest segment (line_coverage.hpp): anti-aliased, full width at half coverage
//    equal to the width at any distance, resolution or curvature.
// 4. Where a mirror or a glass shows a surface, a second grid of the same points compares the
//    surfaces at the ends of their paths (reflected_lines.hpp), drawn first and the lines above
//    over them; a scene without a mirror or glass, or with lines.inReflections false, has none.
// Every value depends only on the scene and the grid, so the image is the same for any thread
// count.
#include <cstddef>

#include <celray/scene.hpp>
#include <celray/trace.hpp>
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

struct LineStats {
    std::size_t rays = 0;       // grid and bisection rays traced by the pass
    std::size_t crossings = 0;  // grid edges a line crosses
    double seconds = 0.0;
};

// Whether the pass starts from the framebuffer's lineHits (the pixel-centre hits the tiles traced).
bool featureLinesUseRecords(const Scene& scene);

// Composites the lines into framebuffer.color and, with keepPlanes, fills its lineStrength and
// lineKind (the comparison reads them; a still needs only the colour). Clears both planes when the
// scene draws no lines. Reads framebuffer.lineHits when featureLinesUseRecords(scene) and they are
// there. Runs its parallel loops in the caller's task arena (the render's, so its threads are
// already awake). Throws Error("render interrupted") on cancel.
void drawFeatureLines(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, Framebuffer& framebuffer,
                      bool keepPlanes, const RenderOptions& options, LineStats* stats = nullptr);

}  // namespace celray
