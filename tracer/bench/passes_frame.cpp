#include "tracer/bench/passes_frame.hpp"

#include <chrono>

#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/image_file.hpp>
#include "toon/base/timing.hpp"

namespace celray::bench {

double PassesFrame::plain(const Scene& scene, const TraceScene& traced, int threads) const {
    RenderOptions options;
    options.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    writeImage(render(scene, traced, options), scratch_.path() + "/plain.png");
    return secondsSince(start);
}

double PassesFrame::passes(const Scene& scene, const TraceScene& traced, int threads) const {
    RenderOptions options;
    options.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    const AovFrame frame = renderAovFrame(scene, traced, options, nullptr, AovRecords::AsFile);  // as celray render --aov
    writeImage(frame.color(), scratch_.path() + "/passes.png");
    frame.writePasses(scratch_.path() + "/passes.exr");
    return secondsSince(start);
}

}  // namespace celray::bench
