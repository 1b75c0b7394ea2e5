#pragma once
// Private to tracer/: traces and shades one tile. Split from the scheduler so the bench can time
// the same kernel the renderer runs.
//
// A tile is 8x8 pixels, four 4x4 packets. Per packet and sub-pixel sample: the rays come from the
// precomputed grid, one rtcIntersect16 with the coherent flag, the seed's shading for all 16 lanes
// at once (packet_shading.hpp), one rtcOccluded16 for the lanes a blocked light would change, and
// the colours go to a tile-local accumulator that is copied out once. Nothing is allocated per
// tile or per pixel.
#include <embree3/rtcore.h>

#include <vector>

#include "toon/shading/material.hpp"
#include "toon/shading/toon_preset.hpp"
#include "tracer/embree_impl.hpp"
#include "tracer/framebuffer.hpp"
#include "tracer/lane_kernels.hpp"
#include "tracer/packet_shading.hpp"
#include "tracer/primary_rays.hpp"
#include "tracer/ray_camera.hpp"

namespace celray {

constexpr int kTileSize = 8;

struct ShadingContext {
    RTCScene scene;
    PrimaryRayGrid grid;
    ShadingConstants constants;
    std::vector<ShadingObject> objects;
    ShadowSetup shadowSetup;
    glm::vec3 background;
    bool shadows;
    int width, height, samples;
    bool clampSamples;
    bool keepRecords;
};

ShadingContext makeShadingContext(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera,
                                  bool shadows, bool clampSamples, bool keepRecords);

struct TileCounters {
    std::size_t primaryRays = 0;
    std::size_t shadowRays = 0;
};

// Renders pixels [x0, x0 + 8) x [y0, y0 + 8) (clipped to the image) into the framebuffer.
void renderTile(const ShadingContext& context, int x0, int y0, Framebuffer& framebuffer, TileCounters& counters);

}  // namespace celray
