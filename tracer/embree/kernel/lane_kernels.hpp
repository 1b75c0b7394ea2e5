#pragma once
// The vector parts of the tile loop: unprojecting a packet of primary rays, the seed's shading and
// the shadow-ray setup, sixteen lanes at a time. lane_kernels.cpp compiles the same source
// (lane_kernels.inc) once per instruction set, AVX-512, AVX2 and the x86-64 baseline, and picks
// the best the CPU runs when first asked. The build never fuses a multiply and an add
// (-ffp-contract=off on celray_tracer), so every variant rounds exactly like the scalar code and an
// image does not depend on the machine's vector unit. Private to tracer/.
#include <embree3/rtcore.h>

#include <vector>

#include <glm/glm.hpp>

#include "toon/shading/fill_light.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"
#include "tracer/embree/kernel/primary_rays.hpp"

namespace celray {

// Per render: how shadow rays leave a hit point.
struct ShadowSetup {
    glm::mat3 viewToWorld{1.0f};
    glm::vec3 lightWorld{0.0f};
    glm::vec3 fixedDirection{0.0f};  // world direction to the light when it does not depend on the point
    bool towardsPoint = false;       // segments to a point light rather than rays to infinity
    // (A fill light's rays go towards lightWorld, or along fixedDirection; viewToWorld unread.)
    float epsilon = 0.0f;            // offset along the geometric normal
};

// A packet's share of the tile accumulator: the sum over samples of colour * weight.
struct PacketPixels {
    alignas(64) float r[kShadeLanes], g[kShadeLanes], b[kShadeLanes], a[kShadeLanes];
};

struct LaneKernels {
    const char* name;
    // Near and far points, perspective divide, origin and direction as floats; tfar 1 for lanes
    // inside the image (valid -1) and -inf for the others (valid 0); hits cleared. Returns the
    // number of lanes inside.
    int (*unproject)(const RayBlock& block, RTCRayHit16& packet, int* valid);
    void (*shade)(const ShadingConstants& constants, const PacketHits& hits, const GatheredLanes& gathered,
                  PacketSurface& out);
    void (*color)(const ShadingConstants& constants, const PacketSurface& surface, const int* shadowed, PacketColor& out);
    // pixels += weight * (hit ? (colour, 1) : (background, 0)), each sample clamped to [0, 1] first
    // when `clamp` (as glm::clamp), exactly as the scalar accumulation; `first` starts the sum at 0.
    void (*accumulate)(const PacketColor& color, const int* hit, const glm::vec4& background, bool clamp, float weight,
                       bool first, PacketPixels& pixels);
    // hit = valid and geomID != RTC_INVALID_GEOMETRY_ID, lane by lane; returns whether any lane hit.
    int (*hitMask)(const int* valid, const unsigned* geomID, int* hit);
    // The packet's pixels to the framebuffer: block row j (lanes 4j .. 4j + 3) is four RGBA
    // pixels; its columns first .. first + count - 1 lie inside the image and go to rows[j] on.
    // Whole rows are written with streaming stores: call streamFence() before others read them.
    void (*storePixels)(const PacketPixels& pixels, glm::vec4* const* rows, int first, int count, int rowCount);
    // The same rows all set to one value (a packet that saw only background).
    void (*fillPixels)(const glm::vec4& value, glm::vec4* const* rows, int first, int count, int rowCount);
    // Returns the number of shadow rays; need[lane] is -1 where one was set up.
    int (*shadowRays)(const ShadowSetup& setup, const PacketSurface& surface, const int* hit, const RTCHit16& hits,
                      RTCRay16& ray, int* need);
    // A fill light's rays for the lanes where need[lane] is set, by the key light's offset rule.
    int (*fillShadowRays)(const ShadowSetup& setup, const PacketSurface& surface, const int* need, const RTCHit16& hits,
                          RTCRay16& ray);
    // weight[lane] = the fill light's step * cone (fill_light.hpp) where on[lane] is set, else 0.
    void (*fillWeights)(const LightView& light, float bandThreshold, const PacketSurface& surface, const int* on, float* weight);
    // colour += diffuse * radiance * weight in the lanes of positive weight.
    void (*addFill)(const LightView& light, const PacketSurface& surface, const float* weight, PacketColor& color);
};

// Orders this thread's streaming stores before whatever it does next (a TBB task's end).
void streamFence();

// The variants this CPU can run, best first; the first is what the renderer uses.
const std::vector<const LaneKernels*>& laneKernelVariants();
inline const LaneKernels& laneKernels() { return *laneKernelVariants().front(); }

// The primary rays of the 4x4 block at (bx, by), sample (sx, sy), with hits cleared; see unproject.
inline int fillPrimaryPacket(const LaneKernels& kernels, const PrimaryRayGrid& grid, int bx, int by, int sx, int sy,
                             RTCRayHit16& packet, int* valid) {
    if (grid.directRays()) return grid.fillDirect(bx, by, sx, sy, packet, valid);
    return kernels.unproject(grid.block(bx, by, sx, sy), packet, valid);
}

}  // namespace celray
