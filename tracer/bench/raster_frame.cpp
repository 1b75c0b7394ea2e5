#include "tracer/bench/raster_frame.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <vector>

#include "toon/raster/raster_renderer.hpp"
#include "tracer/bench/timing_summary.hpp"
#include "toon/base/timing.hpp"

namespace celray::bench {

RasterTiming timeRasterFrame(const Scene& scene, int repeat) {
    RasterTiming timing;
    try {
        const auto start = std::chrono::steady_clock::now();
        raster::RasterRenderer renderer(scene);
        timing.setupSeconds = secondsSince(start);
        timing.device = renderer.deviceDescription();
        renderer.render();  // the first frame pays for lazy driver work (llvmpipe compiles its shaders on first use)
        std::vector<double> seconds;
        for (int i = 0; i < std::max(1, repeat); ++i) {
            const raster::RasterFrame frame = renderer.render();
            seconds.push_back(frame.drawSeconds + frame.readSeconds);
        }
        const TimingSummary summary = summarize(seconds);
        timing.frameSeconds = summary.median;
        timing.frameMinSeconds = summary.min;
        timing.available = true;
    } catch (const std::exception& e) {
        timing.available = false;
        timing.reason = e.what();
    }
    return timing;
}

}  // namespace celray::bench
