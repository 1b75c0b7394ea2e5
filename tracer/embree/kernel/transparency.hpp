#pragma once
// Private to tracer/: the material's opacity, blended in depth order. A primary ray whose hit has
// opacity < 1 goes on past it (the same ray, tnear just beyond the hit: no new origin, no random
// choice), every surface it meets is shaded by the one toon model, and the layers are composited
// front to back with the over operator on premultiplied colour:
//     C += (1 - A) * opacity * colour,   A += (1 - A) * opacity,
// until a layer is opaque, the ray leaves the scene (the background then fills 1 - A, with alpha
// 0), the accumulated alpha reaches kStopAlpha, or kMaxLayers layers were shaded (what lies behind
// is then dropped: under a thousandth of the pixel). Shadow rays through such surfaces follow the
// toon rule in lightTransmitted(). A scene whose every material is opaque never enters this file:
// its pixels are those of the plain kernel, bit for bit.
#include <embree3/rtcore.h>

#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"

namespace celray {

struct ShadingContext;
struct TileCounters;

// A semi-transparent stack stops at this accumulated alpha: the remainder is under half an
// 8-bit level, so nothing behind could change a written pixel by more than rounding.
constexpr float kStopAlpha = 0.999f;
// And at this many layers: 64 layers of opacity 0.1 already pass kStopAlpha, so only a stack of
// thinner layers than that deeper than 64 is cut, and a pixel's cost stays bounded.
constexpr int kMaxLayers = 64;
// A shadow ray's transmittance below this is a shadow (the toon look: a shadow is in or out,
// as the bands are).
constexpr float kShadowTransmittance = 0.5f;

// The opacity in [0, 1] of the surface each hit lane shows (1 in lanes without a hit).
void laneOpacity(const ShadingObject* objects, const std::uint32_t* object, const std::uint32_t* primitive,
                 const int* hit, float* opacity);

// Whether any hit lane shows a semi-transparent surface: only such packets are composited.
bool anyLaneTransparent(const ShadingObject* objects, const std::uint32_t* object, const std::uint32_t* primitive, const int* hit);

// Whether any material of the scene's objects is less than opaque.
bool anyTransparent(const std::vector<ShadingObject>& objects);

// The composite of the layers along the packet's primary rays. `first` is the traced packet
// (its hits resolved) with its shaded colour `firstColor`; out gets per lane the premultiplied
// colour over the background (c.background with alpha 0) and the alpha, each layer's colour
// clamped to [0, 1] first when `clamp` (as a fixed-point framebuffer clamps a fragment before it
// blends). Lanes without a hit get the background. Returns nothing; rays go to counters.
void compositeLayers(const ShadingContext& c, const RTCRayHit16& first, const int* hit, const unsigned* object,
                     const PacketColor& firstColor, bool clamp, int bx, int by, int sx, int sy, PacketPixels& out,
                     TileCounters& counters);

// pixels += weight * sample, the first sample starting at +0: the accumulator of
// LaneKernels::accumulate for lanes whose sample is already a composite.
void accumulateComposite(const PacketPixels& sample, float weight, bool first, PacketPixels& pixels);

// The key light's shadow test through semi-transparent surfaces. `ray` holds the shadow rays as
// they were set up (before rtcOccluded16 changed tfar); shadowed[lane] is set where occlusion
// found something. Each such lane is traced again surface by surface, the light's transmittance
// T = product of (1 - opacity) over the surfaces met; the lane stays shadowed only when T falls
// below kShadowTransmittance (an opaque surface: T = 0). Returns the rays traced.
std::size_t lightTransmitted(const ShadingContext& c, const RTCRay16& ray, int* shadowed);

}  // namespace celray
