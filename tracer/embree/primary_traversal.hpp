#pragma once
// Embree's bare traversal of exactly the primary rays a render shoots: same ray grid, same 8x8
// tiles and TBB schedule as the renderer, nothing shaded or stored. This is the limit a render
// is measured against; the single-ray mode is the baseline packets are measured against.
#include <cstddef>
#include <string>
#include <vector>

#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray::bench {

enum class TraversalMode {
    Single,      // one rtcIntersect1 per ray
    Packet16,    // four rtcIntersect16 per 8x8 tile (what the renderer uses)
    Packet8,     // eight rtcIntersect8 per 8x8 tile (4x2 blocks)
    Stream16x4,  // one rtcIntersectNM (N = 16, M = 4) per tile
    Stream1M,    // one rtcIntersect1M of the tile's 64 rays
};

const char* traversalModeName(TraversalMode mode);
bool parseTraversalMode(const std::string& name, TraversalMode& out);
const std::vector<TraversalMode>& allTraversalModes();

struct TraversalResult {
    double seconds = 0.0;
    std::size_t rays = 0;
    std::size_t hits = 0;  // a checksum that both modes must agree on
};

// One frame of primary rays (scene.image size, one sample per pixel) with `threads` workers
// (0: all cores). `coherent` sets RTC_INTERSECT_CONTEXT_FLAG_COHERENT.
TraversalResult tracePrimaryRays(const Scene& scene, const TraceScene& traced, TraversalMode mode, int threads,
                                 bool coherent = true);

}  // namespace celray::bench
