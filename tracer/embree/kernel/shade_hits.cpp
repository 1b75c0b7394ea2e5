#include "tracer/embree/kernel/shade_hits.hpp"

#include <algorithm>
#include <limits>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"
#include "tracer/embree/kernel/toon_looks.hpp"
#include "tracer/embree/kernel/transparency.hpp"

namespace celray {

namespace {

constexpr int N = kShadeLanes;
constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

// Occluded lanes come back with tfar = -inf. In a scene with semi-transparent materials a blocked
// lane is traced again through what blocked it (transparency.hpp: lightTransmitted).
void traceShadowRays(const ShadingContext& c, const PacketSurface& s, const int* hit, const RTCHit16& h, int* shadowed,
                  TileCounters& counters) {
    alignas(64) RTCRay16 ray;
    alignas(64) int need[N];
    const int active = laneKernels().shadowRays(c.shadowSetup, s, hit, h, ray, need);
    if (active == 0) return;
    alignas(64) RTCRay16 setUp;
    if (c.transparent) setUp = ray;
    RTCIntersectContext context = coherentContext();
    if (c.instances->any)
        occludedByLane(c.scene, need, ray);
    else
        rtcOccluded16(need, c.scene, &context, &ray);
    counters.shadowRays += std::size_t(active);
    for (int i = 0; i < N; ++i) shadowed[i] = need[i] && ray.tfar[i] == -kInf;
    if (c.transparent && std::any_of(shadowed, shadowed + N, [](int x) { return x != 0; }))
        counters.shadowRays += lightTransmitted(c, setUp, shadowed);
}

void shadeHits(const ShadingContext& c, const PacketHits& hits, const PacketTriangles& triangles, const RTCRayHit16& rh,
               int bx, int by, int sx, int sy, PacketSurface& surface, PacketColor& color, int* shadowed, int* textured,
               int* occluded, float* reflected, std::uint32_t* look, PacketColor& lookColor, TileCounters& counters,
               const SeenAlong* along) {
    std::fill(shadowed, shadowed + N, 0);
    std::fill(textured, textured + N, 0);
    std::fill(occluded, occluded + N, 0);
    std::fill(reflected, reflected + N, 0.0f);
    shadeSurface(c.constants, c.objects.data(), hits, triangles, surface);
    if (c.textures) {
        if (!along)
            c.textures->apply(hits, bx, by, sx, sy, c.samples, surface, textured);
        else if (along->right && along->up)
            c.textures->applyAlong(hits, *along->right, *along->up, surface, textured);
    }
    if (c.shadows) traceShadowRays(c, surface, hits.hit, rh.hit, shadowed, counters);
    if (c.looks.empty())
        toonColor(c.constants, surface, shadowed, color);
    else
        toonColorByLook(c, hits, surface, shadowed, look, lookColor, color);
    // After the key light's colour; a blocked fill light marks the lane shadowed too.
    if (!c.fills.lights.empty())
        counters.shadowRays += addFillLights(c.fills, c.scene, surface, hits.hit, rh.hit, color, shadowed);
    // Last: the occlusion darkens the whole lit colour, fills included.
    if (c.occlusion.enabled) counters.occlusionRays += applyOcclusion(c.occlusion, c.scene, surface, hits.hit, color, occluded, along ? along->ray : nullptr);
    // Mirrors and glass: what their bounce rays see replaces their share of the colour.
    if (c.secondary.enabled && !along) applySecondary(c, BounceInput{rh, hits, surface}, bx, by, sx, sy, color, reflected, counters);
}

}  // namespace celray
