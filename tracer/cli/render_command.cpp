#include "tracer/cli/render_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "tracer/cli/output_arguments.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/view_warnings.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/image_file.hpp>
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"
#include <celray/error.hpp>
#include <celray/trace.hpp>
#include "toon/base/timing.hpp"

namespace celray::cli {

namespace {

struct RenderArguments {
    SceneArguments scene;
    OutputArguments encoding;  // --alpha, --color-space, --filter
    std::string output;
    int threads = 0;
    std::string quality = "low";
};

int runRender(const RenderArguments& args) {
    prepareImageFile(args.output);  // an EXR's image module loads beside the scene and the trace
    checkWritableImagePath(args.output);
    StageTimer timer;
    LoadedScene loaded = loadSceneWithArguments(args.scene, timer);
    applyOutputArguments(args.encoding, loaded.scene);
    const Scene& scene = loaded.scene;
    refuseToOverwriteInputs(args.output, scene);
    throwIfInterrupted();

    BuildOptions build;
    build.cancel = &interruptFlag();
    if (!parseBuildQuality(args.quality, build.quality)) throw UsageError("--quality " + args.quality + ": expected low, medium or high");
    const TraceScene traced(scene, build);
    timer.add("bvh", traced.buildSeconds());

    RenderOptions options;
    options.threads = args.threads;
    options.clampSamples = !isFloatFormat(args.output);
    options.progress = ProgressLine::fraction("tracing");
    options.cancel = &interruptFlag();
    RenderStats stats;
    const Image framebuffer = render(scene, traced, options, &stats);
    ProgressLine::clear();
    timer.add("trace", stats.seconds - stats.lineSeconds);
    if (stats.lineSeconds > 0.0) timer.add("lines", stats.lineSeconds);
    throwIfInterrupted();

    const auto writeStart = std::chrono::steady_clock::now();
    writeImage(framebuffer, args.output, imageEncoding(scene));
    timer.add("write", secondsSince(writeStart));
    const auto checkStart = std::chrono::steady_clock::now();
    printWarnings(viewWarnings(scene, traced, framebuffer));
    timer.add("view check", secondsSince(checkStart));
    timer.print(args.scene.verbose);
    if (args.scene.verbose) {
        const double mrays = double(stats.primaryRays + stats.shadowRays + stats.lineRays) / stats.seconds * 1e-6;
        // The tracer's arena ran this many workers (--threads N runs N whatever the CPU set).
        std::fprintf(stderr, "celray: %zu triangles, %dx%d, %zu primary + %zu shadow + %zu line rays, %.1f Mrays/s, %d threads\n",
                     loaded.triangles, scene.image.width, scene.image.height, stats.primaryRays, stats.shadowRays, stats.lineRays,
                     mrays, arenaConcurrency(args.threads));
    }
    return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<RenderArguments>();
    CLI::App* command = app.add_subcommand("render", "ray-trace the toon look of a scene to an image file");
    addSceneArguments(*command, args->scene);
    addOutputArguments(*command, args->encoding);
    command->add_option("-o,--output", args->output, "output image; the format follows the extension (.png .exr .tif .jpg)")->required();
    command->add_option("--threads", args->threads, "worker threads (default: all cores); the image does not depend on it")
        ->check(CLI::Range(0, 4096));
    command->add_option("--quality", args->quality, "BVH build quality: low (default: the fastest build, and the fastest still overall), medium or high");
    command->callback([args, &exitCode] { exitCode = runRender(*args); });
}

}  // namespace celray::cli
