#include "tracer/bench/passes_frame.hpp"

#include <chrono>
#include <filesystem>
#include <system_error>

#include <unistd.h>

#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include "toon/base/timing.hpp"

namespace celray::bench {

PassesFrame::PassesFrame() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    folder_ = ((ec ? std::filesystem::path(".") : base) / ("celray-bench-passes-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw Error(folder_ + ": cannot make the bench's folder for the passes (" + ec.message() + ")");
}

PassesFrame::~PassesFrame() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);  // nothing to report from a destructor
}

double PassesFrame::plain(const Scene& scene, const TraceScene& traced, int threads) const {
    RenderOptions options;
    options.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    writeImage(render(scene, traced, options), folder_ + "/plain.png");
    return secondsSince(start);
}

double PassesFrame::passes(const Scene& scene, const TraceScene& traced, int threads) const {
    RenderOptions options;
    options.threads = threads;
    const auto start = std::chrono::steady_clock::now();
    AovRender rendered = renderWithAovs(scene, traced, options);
    writeImage(rendered.color, folder_ + "/passes.png");
    writeChannelImage(rendered.passes, folder_ + "/passes.exr");
    return secondsSince(start);
}

}  // namespace celray::bench
