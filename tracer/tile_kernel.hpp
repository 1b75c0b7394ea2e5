#pragma once
// Private to tracer/: traces and shades one tile. Split from the scheduler so the bench can time
// the same kernel the renderer runs.
#include <embree3/rtcore.h>

#include <vector>

#include "toon/shading/material.hpp"
#include "toon/shading/toon_preset.hpp"
#include "tracer/embree_impl.hpp"
#include "tracer/framebuffer.hpp"
#include "tracer/ray_camera.hpp"

namespace celray {

constexpr int kTileSize = 8;
constexpr int kPacketSize = 16;  // a 4x4 pixel block

struct ShadingContext {
    RTCScene scene;
    const RayCamera* camera;
    glm::mat4 view;
    glm::vec4 lightView;
    glm::vec3 lightWorld;
    LightingMode lighting;
    ToonPreset toon;
    glm::vec3 background;
    std::vector<ObjectShadingData> objects;
    std::vector<Material> materials;
    bool shadows;
    float shadowEpsilon;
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
