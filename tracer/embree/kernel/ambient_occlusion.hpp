#pragma once
// Stepped ambient occlusion in the tile kernel (toon_ao.hpp): after a packet's toon colour, each
// hit lane casts the scene's `samples` occlusion rays, one rtcOccluded16 packet per sample, over
// the hemisphere around its shading normal (turned to face the camera), and its colour is
// darkened by the step its blocked share falls in (shade_occlusion.inc, through occludedColor).
// The directions are one fixed cosine-weighted spiral in the normal's frame, the same for every
// pixel and sample: the result depends on the point alone, never on the thread or the tile order,
// and neighbouring points change step only where their occlusion does (clean step edges, no
// per-pixel jitter to dither them).
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <celray/toon_ao.hpp>
#include "tracer/embree/kernel/packet_shading.hpp"

namespace celray {

struct Scene;

struct OcclusionSetup {
    bool enabled = false;
    ToonAmbientOcclusion ao;
    glm::mat3 viewToWorld{1.0f};
    float start = 0.0f;               // the rays' tnear: past the hit point's rounding and its own facets
    std::vector<glm::vec3> directions;  // unit, in the normal's frame (z along the normal)
    bool instances = false;           // occlusion lane by lane (hit_object.hpp: occludedByLane)
};

// Enabled when the scene's general model has ao on; epsilon is the shadow rays' offset.
OcclusionSetup makeOcclusionSetup(const Scene& scene, const glm::mat3& viewToWorld, float epsilon, bool instances);

// Darkens the hit lanes of `color` (not the silhouette's); sets occluded[lane] to 1 where a step
// above none was applied. Returns the number of rays traced. `along`: the rays that met the points
// when they are a mirror's or a glass's bounces (the hemisphere then faces back along each ray
// rather than towards the camera).
std::size_t applyOcclusion(const OcclusionSetup& setup, RTCScene scene, const PacketSurface& s, const int* hit,
                           PacketColor& color, int* occluded, const RTCRay16* along = nullptr);

}  // namespace celray
