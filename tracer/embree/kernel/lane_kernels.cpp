#include "tracer/embree/kernel/lane_kernels.hpp"

#include "toon/shading/fill_light.hpp"
#include <celray/toon_model.hpp>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace celray {

static_assert(RTC_INVALID_GEOMETRY_ID == 0xFFFFFFFFu, "hitMask compares geometry IDs with all ones");

// One copy of the kernels per instruction set. The target pragma covers only the functions defined
// between push and pop, so the glm and standard library code they call keeps the baseline build
// (no inline function is ever emitted with instructions an older CPU lacks).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CELRAY_LANES_X86 1
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,avx2,avx")
#define CELRAY_STREAM_BYTES 64
namespace lanes_avx512 {
#include "tracer/embree/kernel/lane_kernels.inc"
}  // namespace lanes_avx512
#undef CELRAY_STREAM_BYTES
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx2,avx")
#define CELRAY_STREAM_BYTES 32
namespace lanes_avx2 {
#include "tracer/embree/kernel/lane_kernels.inc"
}  // namespace lanes_avx2
#undef CELRAY_STREAM_BYTES
#pragma GCC pop_options
#endif

#if defined(__SSE2__)
#define CELRAY_STREAM_BYTES 16
#else
#define CELRAY_STREAM_BYTES 0
#endif
namespace lanes_baseline {
#include "tracer/embree/kernel/lane_kernels.inc"
}  // namespace lanes_baseline
#undef CELRAY_STREAM_BYTES

namespace {

#define CELRAY_KERNEL_TABLE(ns, label) LaneKernels{label, ns::unproject, ns::shade, ns::color, ns::accumulate, ns::hitMask, ns::storePixels, ns::fillPixels, ns::shadowRays, ns::fillShadowRays, ns::fillWeights, ns::addFill}

std::vector<const LaneKernels*> detectVariants() {
    std::vector<const LaneKernels*> variants;
#ifdef CELRAY_LANES_X86
    static const LaneKernels avx512 = CELRAY_KERNEL_TABLE(lanes_avx512, "avx512");
    static const LaneKernels avx2 = CELRAY_KERNEL_TABLE(lanes_avx2, "avx2");
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw"))
        variants.push_back(&avx512);
    if (__builtin_cpu_supports("avx2")) variants.push_back(&avx2);
#endif
    static const LaneKernels baseline = CELRAY_KERNEL_TABLE(lanes_baseline, "baseline");
    variants.push_back(&baseline);
    return variants;
}

}  // namespace

void streamFence() {
#if defined(__SSE2__)
    _mm_sfence();
#endif
}

PacketRays packetRays(const PrimaryRayGrid& grid, int bx, int by, int sx, int sy, int variant) {
    const auto& variants = laneKernelVariants();
    const LaneKernels& kernels = variant >= 0 && std::size_t(variant) < variants.size() ? *variants[std::size_t(variant)] : *variants.front();
    alignas(64) RTCRayHit16 packet;
    PacketRays out;
    fillPrimaryPacket(kernels, grid, bx, by, sx, sy, packet, out.valid);
    const float* origin[3] = {packet.ray.org_x, packet.ray.org_y, packet.ray.org_z};
    const float* direction[3] = {packet.ray.dir_x, packet.ray.dir_y, packet.ray.dir_z};
    for (int k = 0; k < 3; ++k) {
        std::memcpy(out.origin[k], origin[k], sizeof out.origin[k]);
        std::memcpy(out.direction[k], direction[k], sizeof out.direction[k]);
    }
    return out;
}

const std::vector<const LaneKernels*>& laneKernelVariants() {
    static const std::vector<const LaneKernels*> variants = detectVariants();
    return variants;
}

}  // namespace celray
