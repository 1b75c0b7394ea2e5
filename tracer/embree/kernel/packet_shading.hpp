#pragma once
// The toon shading for a packet of 16 hits at once, in structure-of-arrays form: every step is
// vector code (lane_kernels.hpp). Each lane performs exactly the float operations, in exactly the
// order, of the scalar path (normal interpolation and transforms as glm evaluates them, then
// shadeToon, both colour rules being one source: toon/shading/shade_point.inc), so a
// packet-shaded pixel is bit for bit the pixel shadeToon gives; the test
// tests/tracer/packet_shading_matches_scalar_test.cpp checks that lane by lane for every compiled
// variant, and packet_shading_analytic_test holds both to values worked out by hand. No
// Embree type appears here: the tile kernel points the hit views at Embree's arrays, tests at
// their own.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>
#include <celray/toon_preset.hpp>
#include "toon/shading/toon_shading.hpp"

namespace celray {

constexpr int kShadeLanes = 16;

// One scene object as shading sees it.
struct ShadingObject {
    glm::mat3 normalMatrix{1.0f};         // mat3(transpose(inverse(view * model)))
    const glm::vec3* normals = nullptr;   // object-space vertex normals
    const glm::uvec3* triangles = nullptr;
    std::size_t vertexCount = 0;          // normals[0 .. vertexCount); 0: unknown (no vector gathers)
    Material material;                    // every triangle's, unless `slots` is set
    // Per-triangle material slots into `slotMaterials`; null when the object has one material
    // (then no lane reads a slot, and the packet path is the one-material path of old).
    const std::uint32_t* slots = nullptr;
    std::vector<Material> slotMaterials;
};

// The material of triangle `primitive` of `object`.
inline const Material& triangleMaterial(const ShadingObject& object, std::uint32_t primitive) {
    return object.slots ? object.slotMaterials[object.slots[primitive]] : object.material;
}

// Per render: what does not change from pixel to pixel.
struct ShadingConstants {
    glm::mat4 view{1.0f};
    glm::vec4 lightView{0.0f};  // view * light position
    ToonPreset toon;            // its lighting mode picks the light direction rule
    glm::vec3 lightColor{1.0f};  // read by the general toon model only (ToonPreset::model)
    // The key light's intensity and cone (key_light.hpp); when it scales, the lane kernel applies
    // it to every lane's intensity (toon/shading/shade_point.inc's keyLightScaled).
    LightView key;
    bool parallelView = false;  // an orthographic camera (Camera::parallel): N.V reads +z
};

// Views of 16 lanes of traversal results. hit[lane] is nonzero where the lane carries a ray that
// hit; the other lanes are not read beyond that flag.
struct PacketHits {
    const float *orgX, *orgY, *orgZ;
    const float *dirX, *dirY, *dirZ;
    const float *t, *u, *v;
    const std::uint32_t *object, *primitive;
    const int* hit;
    // Set for rays a mirror or a glass sent (secondary_rays.hpp): each point is then seen back
    // along its ray's direction (the N.V line and the rim), not from the camera.
    bool secondary = false;
};

// Everything about the visible points that does not depend on the shadow test. Lanes without a
// hit hold zeros.
struct PacketSurface {
    alignas(64) float normalX[kShadeLanes], normalY[kShadeLanes], normalZ[kShadeLanes];  // normalize(fragNormal)
    alignas(64) float viewX[kShadeLanes], viewY[kShadeLanes], viewZ[kShadeLanes];        // fragPosition
    alignas(64) float worldX[kShadeLanes], worldY[kShadeLanes], worldZ[kShadeLanes];
    alignas(64) float lightX[kShadeLanes], lightY[kShadeLanes], lightZ[kShadeLanes];     // unit light direction, view space
    alignas(64) float intensity[kShadeLanes];  // max(0, N.L) (times the key's intensity and cone) before the shadow test
    alignas(64) float facing[kShadeLanes];     // max(0, N.V)
    alignas(64) int silhouette[kShadeLanes];
    alignas(64) int spared[kShadeLanes];  // a flat triangle where the preset bounds the N.V line and the rim
    // The lane's material, gathered once.
    alignas(64) float ambientR[kShadeLanes], ambientG[kShadeLanes], ambientB[kShadeLanes];
    alignas(64) float diffuseR[kShadeLanes], diffuseG[kShadeLanes], diffuseB[kShadeLanes];
    alignas(64) float shininess[kShadeLanes];
};

// The hit triangles' vertex indices. Reading them and then the vertex normals misses the cache
// (the traversal never touched these arrays), so a tile first prefetches the indices of all its
// packets, then reads them and prefetches the normals, and only then shades: the misses of all
// lanes overlap instead of queueing one level after another.
struct PacketTriangles {
    alignas(64) std::uint32_t x[kShadeLanes], y[kShadeLanes], z[kShadeLanes];  // 0 in lanes without a hit
};
// What the lanes read from memory at scattered places: the vertex normals of the hit triangle,
// unless every hit lane lies on one object the object's normal matrix, and unless every hit lane
// has one material that material (in PacketSurface). Lanes without a hit hold zeros.
struct GatheredLanes {
    alignas(64) float normals[9][kShadeLanes];  // n0.xyz, n1.xyz, n2.xyz
    alignas(64) float u[kShadeLanes], v[kShadeLanes];
    alignas(64) float m[9][kShadeLanes];        // normal matrix, column-major
    const ShadingObject* shared = nullptr;      // when set, m was not filled
    const Material* material = nullptr;         // when set (only with shared), the material lanes were not filled
    // When set (with shared), the normals and u, v were not gathered either: the kernel loads them
    // with vector gathers from shared->normals at these vertex indices.
    const PacketTriangles* vertices = nullptr;
};

// The instruction-set variants of the lane code this CPU runs, best first ("avx512", "avx2",
// "baseline"); variant -1 is the best one.
std::vector<std::string> shadingVariants();

void prefetchTriangles(const ShadingObject* objects, const PacketHits& hits);
void fetchTriangles(const ShadingObject* objects, const PacketHits& hits, PacketTriangles& out);

void shadeSurface(const ShadingConstants& constants, const ShadingObject* objects, const PacketHits& hits,
                  const PacketTriangles& triangles, PacketSurface& out, int variant = -1);
// The same, fetching the triangles itself.
void shadeSurface(const ShadingConstants& constants, const ShadingObject* objects, const PacketHits& hits,
                  PacketSurface& out, int variant = -1);

struct PacketColor {
    alignas(64) float r[kShadeLanes], g[kShadeLanes], b[kShadeLanes];
    alignas(64) float intensity[kShadeLanes];  // after the shadow test, as ToonSample::intensity
};

// The toon colour (the seed's bands, or the general model when constants.toon has one), from
// the one shading source in every lane; shadowed[lane] nonzero means a shadow ray found the light
// blocked.
void toonColor(const ShadingConstants& constants, const PacketSurface& surface, const int* shadowed, PacketColor& out,
               int variant = -1);

}  // namespace celray
