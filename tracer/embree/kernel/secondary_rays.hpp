#pragma once
// Mirrors and glass in the tile kernel: after a packet's toon colour, the lanes on a material with
// a mirror share or a glass send their reflected and refracted rays as packets of their own, lane
// for lane (lane i of every bounce packet belongs to pixel lane i of the primary packet, so rays of
// neighbouring pixels stay together as long as the surfaces they meet let them). A bounce packet
// is traced with one rtcIntersect16 and shaded by the primary packets' own shadeHits (surface,
// textures, shadows, the toon model of each object's or material's look, fill lights, stepped
// occlusion), each point seen back along its own ray. For the textures' footprint the rays one
// pixel right and up go along, turned by each bounce's tangent plane (planar ray differentials).
// The paths branch depth first: a mirror sends one ray, a glass two (reflection and refraction,
// shared by the exact dielectric Fresnel reflectance); a surface met with no bounce left
// (Scene::maxDepth) shows its own toon colour. No randomness and no Russian roulette: a pixel
// depends on its own rays alone, for any thread count. A branch whose weight is under 1/1024 in
// every channel is not followed (under a quarter of an 8-bit step at full brightness).
#include <cstddef>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "tracer/embree/kernel/packet_shading.hpp"

namespace celray {

struct Scene;
struct ShadingContext;
struct TileCounters;

struct SecondarySetup {
    bool enabled = false;   // a material of the scene is a mirror or a glass, and maxDepth > 0
    int maxDepth = 0;
    float epsilon = 0.0f;   // the bounce rays' offset from the surface, along its geometric normal
    glm::mat3 viewTransposed{1.0f};  // transpose(mat3(view)): a view-space normal back to world space
};

SecondarySetup makeSecondarySetup(const Scene& scene, const glm::mat4& view, float epsilon);

// The hits of a packet whose rays `rays` met the scene (world space, as the tile kernel holds them).
struct LaneRays;
struct BounceInput {
    const RTCRayHit16& rays;
    const PacketHits& hits;
    const PacketSurface& surface;
    const LaneRays* right = nullptr;  // the neighbouring rays (texture_shading.hpp); null: none kept
    const LaneRays* up = nullptr;
};

// Replaces the colour of the lanes `hit` on a traced material (Material::traced) by the toon
// colour's kept share plus what their bounce rays see; `reflected[lane]` gets the share of the
// colour that came from bounces (0 on other lanes). (bx, by, sx, sy): the primary packet's block
// and sample, where the neighbouring rays start. Returns the number of bounce rays traced.
std::size_t applySecondary(const ShadingContext& c, const BounceInput& in, int bx, int by, int sx, int sy, PacketColor& color,
                           float* reflected, TileCounters& counters);

// Where a bounce ray leaving surface point p along `direction` starts: on its own line, epsilon
// off the surface (`side`: the unit geometric normal on the side it leaves by), so a flat
// mirror's reflection is the mirrored camera ray to rounding; a grazing one, whose line would take
// long to clear the surface, along the normal instead. The line pass's paths through mirrors and
// glass (reflected_lines.cpp) start theirs here too, so they follow the rendered bounces.
inline glm::vec3 bounceOrigin(const glm::vec3& p, const glm::vec3& direction, const glm::vec3& side, float epsilon) {
    const float away = glm::dot(direction, side);
    return away > 0.1f ? p + direction * (epsilon / away) : p + side * epsilon;
}

// The direction a unit ray `d` takes into (or out of) a surface with unit normal `n` facing the
// ray (dot(n, d) <= 0), eta the ratio of the indices (outside over inside on the way in), and the
// share reflected: the exact Fresnel reflectance for unpolarised light, 1 under total internal
// reflection (then `refracted` is not set). Exposed for the analytic tests.
float refractRay(const glm::vec3& d, const glm::vec3& n, float eta, glm::vec3& refracted);

}  // namespace celray
