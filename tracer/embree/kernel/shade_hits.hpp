#pragma once
// Private to tracer/: the toon colour of one packet of resolved hits, every light and test the
// scene asks for in their fixed order (surface, textures, the key light's shadow rays, the toon
// model, fill lights, ambient occlusion, mirrors and glass). The tile kernel runs it for the primary hits and the
// transparency layers (transparency.hpp) for each surface behind a semi-transparent one, so every
// layer is shaded by the one model.
#include <cstdint>

#include <embree3/rtcore.h>

#include "tracer/embree/kernel/packet_shading.hpp"

namespace celray {

struct ShadingContext;
struct TileCounters;
struct LaneRays;

// What a bounce packet's points are seen along (secondary_rays.hpp): its own rays, and the rays
// one pixel right and up that followed the same path (null without textures), for the textures'
// footprint. Occlusion then faces back along each ray, and the path's next bounces are the
// caller's to follow.
struct SeenAlong {
    const RTCRay16* ray = nullptr;
    const LaneRays* right = nullptr;
    const LaneRays* up = nullptr;
};

// (bx, by): the 4x4 block, (sx, sy) the sub-pixel sample (the textures' footprint). shadowed,
// textured and occluded are set per lane (0 or nonzero) for the records and passes, reflected to
// the share of the colour mirrors and glass brought (secondary_rays.hpp). With toon
// models of objects' or materials' own (toon_looks.hpp) look receives each lane's look and
// lookColor is the scratch of the looks after the first; untouched otherwise. `along`: the
// points are a mirror's or a glass's bounce hits (primary hits and transparency layers: null);
// one model for both, so a point shows in a mirror what it shows directly.
void shadeHits(const ShadingContext& c, const PacketHits& hits, const PacketTriangles& triangles, const RTCRayHit16& rh,
               int bx, int by, int sx, int sy, PacketSurface& surface, PacketColor& color, int* shadowed, int* textured,
               int* occluded, float* reflected, std::uint32_t* look, PacketColor& lookColor, TileCounters& counters,
               const SeenAlong* along = nullptr);

}  // namespace celray
