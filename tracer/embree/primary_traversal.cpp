#include "tracer/embree/primary_traversal.hpp"

#include <atomic>
#include <chrono>

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/primary_rays.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"
#include "tracer/embree/worker_count.hpp"
#include "toon/base/timing.hpp"

namespace celray::bench {

namespace {

struct Counts {
    std::size_t rays = 0, hits = 0;
};

void countHits(const RTCHit16& hit, const int* valid, Counts& counts) {
    for (int lane = 0; lane < kPacketSize; ++lane) counts.hits += valid[lane] && hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
}

void copyLane(const RTCRay16& from, int lane, RTCRayHit& to) {
    to.ray.org_x = from.org_x[lane];
    to.ray.org_y = from.org_y[lane];
    to.ray.org_z = from.org_z[lane];
    to.ray.dir_x = from.dir_x[lane];
    to.ray.dir_y = from.dir_y[lane];
    to.ray.dir_z = from.dir_z[lane];
    to.ray.tnear = from.tnear[lane];
    to.ray.tfar = from.tfar[lane];
    to.ray.time = 0.0f;
    to.ray.mask = 0xFFFFFFFFu;
    to.ray.id = unsigned(lane);
    to.ray.flags = 0;
    to.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    to.hit.primID = RTC_INVALID_GEOMETRY_ID;
    to.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

// Lanes 8 * half .. 8 * half + 7 of a 4x4 packet: a 4x2 block.
void copyHalf(const RTCRay16& from, int half, RTCRayHit8& to, int* valid8, const int* valid16) {
    for (int i = 0; i < 8; ++i) {
        const int lane = 8 * half + i;
        to.ray.org_x[i] = from.org_x[lane];
        to.ray.org_y[i] = from.org_y[lane];
        to.ray.org_z[i] = from.org_z[lane];
        to.ray.dir_x[i] = from.dir_x[lane];
        to.ray.dir_y[i] = from.dir_y[lane];
        to.ray.dir_z[i] = from.dir_z[lane];
        to.ray.tnear[i] = from.tnear[lane];
        to.ray.tfar[i] = from.tfar[lane];
        to.ray.time[i] = 0.0f;
        to.ray.mask[i] = 0xFFFFFFFFu;
        to.ray.id[i] = unsigned(i);
        to.ray.flags[i] = 0;
        to.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        to.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
        to.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
        valid8[i] = valid16[lane];
    }
}

void traceTile(const LaneKernels& kernels, RTCScene scene, const PrimaryRayGrid& grid, TraversalMode mode,
               RTCIntersectContext& context, int x0, int y0, Counts& counts) {
    alignas(64) RTCRayHit16 packets[4];
    alignas(64) int valid[4][kPacketSize];
    int live[4];
    for (int p = 0; p < 4; ++p) {
        const int bx = x0 + 4 * (p & 1), by = y0 + 4 * (p >> 1);
        live[p] = fillPrimaryPacket(kernels, grid, bx, by, 0, 0, packets[p], valid[p]);
        counts.rays += std::size_t(live[p]);
    }
    switch (mode) {
        case TraversalMode::Single:
            for (int p = 0; p < 4; ++p) {
                for (int lane = 0; lane < kPacketSize; ++lane) {
                    if (!valid[p][lane]) continue;
                    RTCRayHit one;
                    copyLane(packets[p].ray, lane, one);
                    rtcIntersect1(scene, &context, &one);
                    counts.hits += one.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                }
            }
            return;
        case TraversalMode::Packet16:
            for (int p = 0; p < 4; ++p)
                if (live[p] > 0) rtcIntersect16(valid[p], scene, &context, &packets[p]);
            break;
        case TraversalMode::Packet8:
            for (int p = 0; p < 4; ++p) {
                for (int half = 0; half < 2; ++half) {
                    alignas(32) RTCRayHit8 eight;
                    alignas(32) int valid8[8];
                    copyHalf(packets[p].ray, half, eight, valid8, valid[p]);
                    rtcIntersect8(valid8, scene, &context, &eight);
                    for (int i = 0; i < 8; ++i) counts.hits += valid8[i] && eight.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
                }
            }
            return;
        case TraversalMode::Stream16x4:
            // No mask here: lanes past the image edge are switched off by tfar = -inf < tnear.
            rtcIntersectNM(scene, &context, reinterpret_cast<RTCRayHitN*>(packets), 16, 4, sizeof(RTCRayHit16));
            break;
        case TraversalMode::Stream1M: {
            RTCRayHit rays[4 * kPacketSize];
            unsigned n = 0;
            for (int p = 0; p < 4; ++p)
                for (int lane = 0; lane < kPacketSize; ++lane)
                    if (valid[p][lane]) copyLane(packets[p].ray, lane, rays[n++]);
            rtcIntersect1M(scene, &context, rays, n, sizeof(RTCRayHit));
            for (unsigned i = 0; i < n; ++i) counts.hits += rays[i].hit.geomID != RTC_INVALID_GEOMETRY_ID;
            return;
        }
    }
    for (int p = 0; p < 4; ++p) countHits(packets[p].hit, valid[p], counts);
}

}  // namespace

const std::vector<TraversalMode>& allTraversalModes() {
    static const std::vector<TraversalMode> modes = {TraversalMode::Single, TraversalMode::Packet16, TraversalMode::Packet8,
                                                     TraversalMode::Stream16x4, TraversalMode::Stream1M};
    return modes;
}

const char* traversalModeName(TraversalMode mode) {
    switch (mode) {
        case TraversalMode::Single: return "intersect1";
        case TraversalMode::Packet16: return "intersect16";
        case TraversalMode::Packet8: return "intersect8";
        case TraversalMode::Stream16x4: return "intersectNM";
        case TraversalMode::Stream1M: return "intersect1M";
    }
    return "?";
}

bool parseTraversalMode(const std::string& name, TraversalMode& out) {
    for (TraversalMode mode : allTraversalModes()) {
        if (name == traversalModeName(mode)) {
            out = mode;
            return true;
        }
    }
    return false;
}

TraversalResult tracePrimaryRays(const Scene& scene, const TraceScene& traced, TraversalMode mode, int threads, bool coherent) {
    const auto start = std::chrono::steady_clock::now();
    const int width = scene.image.width, height = scene.image.height;
    const RayCamera camera(scene.camera, width, height);
    const PrimaryRayGrid grid(camera, width, height, 1);
    const RTCScene handle = TraceSceneAccess::impl(traced).scene;
    const LaneKernels& kernels = laneKernels();
    const int tilesX = (width + kTileSize - 1) / kTileSize;
    const int tilesY = (height + kTileSize - 1) / kTileSize;
    std::atomic<std::size_t> rays{0}, hits{0};
    tbb::task_arena arena(arenaConcurrency(threads));
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<int>& range) {
            _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
            _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
            Counts counts;
            for (int tile = range.begin(); tile != range.end(); ++tile)
                traceTile(kernels, handle, grid, mode, context, (tile % tilesX) * kTileSize, (tile / tilesX) * kTileSize,
                          counts);
            rays += counts.rays;
            hits += counts.hits;
        });
    });
    TraversalResult result;
    result.seconds = secondsSince(start);
    result.rays = rays;
    result.hits = hits;
    return result;
}

}  // namespace celray::bench
