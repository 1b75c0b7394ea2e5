#pragma once
// `celray bench --explore`: the choices behind the trace path, measured on one scene. Every BVH
// build quality with and without RTC_SCENE_FLAG_ROBUST and RTC_SCENE_FLAG_COMPACT (build time,
// memory, the limit and a full render, and their sum: what a one-off still pays), then every
// traversal call Embree offers for the same primary rays, with and without the coherent flag.
#include <functional>
#include <string>
#include <vector>

#include "tracer/bench/timing_summary.hpp"
#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray::bench {

struct BuildVariant {
    BuildOptions options;
    TimingSummary build, limit, render;
    std::size_t embreeBytes = 0, embreePeakBytes = 0;
};

struct TraversalVariant {
    std::string mode;
    bool coherent = true;
    TimingSummary seconds;
    std::size_t hits = 0;
};

struct Exploration {
    std::vector<BuildVariant> builds;
    std::vector<TraversalVariant> traversals;
    std::size_t rays = 0;
};

Exploration explore(const Scene& scene, const BuildOptions& base, int repeat, int threads,
                    const std::function<void(const std::string&)>& progress);

std::string formatExploration(const Exploration& exploration);

}  // namespace celray::bench
