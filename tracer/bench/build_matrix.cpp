#include "tracer/bench/build_matrix.hpp"

#include <cstdio>
#include <memory>
#include <sstream>

#include "tracer/embree/bvh/build_quality_names.hpp"
#include "tracer/embree/primary_traversal.hpp"
#include "tracer/embree/renderer.hpp"

namespace celray::bench {

namespace {

std::string buildName(const BuildOptions& o) {
    return std::string(buildQualityName(o.quality)) + (o.robust ? " robust" : "") + (o.compact ? " compact" : "");
}

std::string ms(const TimingSummary& t) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%9.1f", t.median * 1e3);
    return buffer;
}

}  // namespace

Exploration explore(const Scene& scene, const BuildOptions& base, int repeat, int threads,
                    const std::function<void(const std::string&)>& progress) {
    Exploration out;
    auto stage = [&](const std::string& what) {
        if (progress) progress(what);
    };
    for (BuildQuality quality : {BuildQuality::Low, BuildQuality::Medium, BuildQuality::High}) {
        for (bool robust : {true, false}) {
            for (bool compact : {false, true}) {
                BuildVariant variant;
                variant.options = base;
                variant.options.quality = quality;
                variant.options.robust = robust;
                variant.options.compact = compact;
                stage("build " + buildName(variant.options));
                // One scene at a time: a 10M-triangle BVH per variant would not fit twelve times.
                std::vector<double> build, limit, frame;
                std::unique_ptr<TraceScene> traced;
                for (int r = 0; r < repeat; ++r) {
                    traced.reset();
                    traced = std::make_unique<TraceScene>(scene, variant.options);
                    build.push_back(traced->buildSeconds());
                }
                variant.embreeBytes = traced->embreeBytes();
                variant.embreePeakBytes = traced->embreePeakBytes();
                for (int r = 0; r < repeat; ++r) {
                    limit.push_back(tracePrimaryRays(scene, *traced, TraversalMode::Packet16, threads).seconds);
                    RenderOptions options;
                    options.threads = threads;
                    RenderStats stats;
                    celray::render(scene, *traced, options, &stats);
                    frame.push_back(stats.seconds);
                }
                variant.build = summarize(build);
                variant.limit = summarize(limit);
                variant.render = summarize(frame);
                out.builds.push_back(variant);
            }
        }
    }
    const TraceScene traced(scene, base);
    for (TraversalMode mode : allTraversalModes()) {
        for (bool coherent : {true, false}) {
            TraversalVariant variant;
            variant.mode = traversalModeName(mode);
            variant.coherent = coherent;
            stage(std::string("traverse ") + variant.mode + (coherent ? " coherent" : " incoherent"));
            std::vector<double> seconds;
            for (int r = 0; r < repeat; ++r) {
                const TraversalResult result = tracePrimaryRays(scene, traced, mode, threads, coherent);
                seconds.push_back(result.seconds);
                variant.hits = result.hits;
                out.rays = result.rays;
            }
            variant.seconds = summarize(seconds);
            out.traversals.push_back(variant);
        }
    }
    return out;
}

std::string formatExploration(const Exploration& e) {
    std::ostringstream out;
    out << "BVH build                     build ms   limit ms  render ms   build+render  embree MiB (peak)\n";
    for (const BuildVariant& b : e.builds) {
        char line[200];
        std::snprintf(line, sizeof line, "%-26s %s  %s  %s  %13.1f  %6.1f (%.1f)\n", buildName(b.options).c_str(),
                      ms(b.build).c_str(), ms(b.limit).c_str(), ms(b.render).c_str(), (b.build.median + b.render.median) * 1e3,
                      double(b.embreeBytes) / 1048576.0, double(b.embreePeakBytes) / 1048576.0);
        out << line;
    }
    out << "\nprimary traversal (" << e.rays << " rays)       ms   Mrays/s  hits\n";
    for (const TraversalVariant& t : e.traversals) {
        char line[200];
        std::snprintf(line, sizeof line, "%-12s %-12s %s  %7.1f  %zu\n", t.mode.c_str(), t.coherent ? "coherent" : "incoherent",
                      ms(t.seconds).c_str(), double(e.rays) / t.seconds.median * 1e-6, t.hits);
        out << line;
    }
    return out.str();
}

}  // namespace celray::bench
