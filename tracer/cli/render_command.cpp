#include "tracer/cli/commands.hpp"

#include <chrono>
#include <filesystem>
#include <cstdio>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "tracer/cli/frame_loop.hpp"
#include "tracer/cli/output_arguments.hpp"
#include "tracer/cli/overlapped_build.hpp"
#include "tracer/cli/render_identity.hpp"
#include "tracer/cli/render_tile_output.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/tile_arguments.hpp"
#include "tracer/cli/view_warnings.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/image_file.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/embree/bvh/build_quality_names.hpp"
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"
#include <celray/error.hpp>
#include <celray/strokes.hpp>
#include <celray/trace.hpp>
#include "toon/base/paths.hpp"
#include <celray/mesh_loader.hpp>
#include "toon/base/timing.hpp"
#include "toon/scene/scene_animation.hpp"

namespace celray::cli {

namespace {

// The passes go to an .exr of their own, never over the colour image.
void checkWritablePassesPath(const std::string& path, const std::string& output) {
    if (lowerExtension(path) != ".exr") throw UsageError("--aov " + path + ": the passes are written as one multi-layer OpenEXR file; name it .exr");
    checkWritableChannelImagePath(path);  // celray writes the EXR itself: OpenImageIO is not loaded for it
    // Resolved, not compared as text: "out/a.exr" and "link-to-out/a.exr" are one file.
    if (samePath(path, output))
        throw UsageError("--aov " + path + ": is the colour image's file too (-o); give the passes a file of their own");
}

// The strokes go to a file of their own, named .svg, never over the image or the passes.
void checkWritableSvgPath(const std::string& path, const std::string& output, const std::string& aov) {
    if (lowerExtension(path) != ".svg") throw UsageError("--svg " + path + ": the strokes are written as SVG; name the file .svg");
    if (samePath(path, output) || (!aov.empty() && samePath(path, aov)))
        throw UsageError("--svg " + path + ": is another output's file too; give the strokes a file of their own");
    // Checked before the render, so a missing folder does not cost the whole render first.
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) throw Error(path + ": the folder " + folder.string() + " does not exist");
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not an SVG file");
}

struct RenderArguments {
    SceneArguments scene;
    OutputArguments encoding;  // --alpha, --color-space, --filter
    std::string output;
    std::string aov;  // the passes' multi-layer EXR, when asked for
    std::string svg;  // the visible lines as vector strokes, when asked for
    int threads = 0;
    std::string quality = "low";
    FrameArguments frames;  // --frame, --frames, --turntable, --skip-existing
    TileArguments tile;     // --tile, --crop
};

std::vector<std::pair<std::string, std::string>> outputOptions(const RenderArguments& args) {
    std::vector<std::pair<std::string, std::string>> outputs{{"-o", args.output}};
    if (!args.aov.empty()) outputs.emplace_back("--aov", args.aov);
    if (!args.svg.empty()) outputs.emplace_back("--svg", args.svg);
    return outputs;
}

int runRender(const RenderArguments& args, const CLI::App& command) {
    if (wantsTile(args.tile)) checkTileOutputs(args.output, args.svg);
    checkWritableImagePath(args.output);
    if (!args.aov.empty()) checkWritablePassesPath(args.aov, args.output);
    if (!args.svg.empty()) checkWritableSvgPath(args.svg, args.output, args.aov);
    planFrames(args.frames, 0, outputOptions(args));  // the options' mistakes before a long load
    BuildOptions build;
    build.cancel = &interruptFlag();
    if (!parseBuildQuality(args.quality, build.quality)) throw UsageError("--quality " + args.quality + ": expected low, medium or high");
    StageTimer timer;
    // The BVH starts as soon as the geometry is final, beside the normals, topology and framing;
    // only geometry the scene checks would pass is handed to it early.
    OverlappedBuild overlapped(build);
    const std::function<void(const Scene&)> start = overlapped.starter();
    LoadedScene loaded = loadSceneWithArguments(args.scene, timer, [&start](const Scene& geometry) {
        try {
            validateGeometry(geometry);
        } catch (const Error&) {
            return;  // built after the checks instead, which then name the problem
        }
        start(geometry);
    });
    applyOutputArguments(args.encoding, loaded.scene);
    const Scene& scene = loaded.scene;
    refuseToOverwriteInputs(args.output, scene);
    if (!args.aov.empty()) refuseToOverwriteInputs(args.aov, scene);
    if (!args.svg.empty()) refuseToOverwriteInputs(args.svg, scene);
    throwIfInterrupted();

    double waited = 0.0;
    const std::unique_ptr<TraceScene> built = overlapped.take(scene, waited);
    const TraceScene& traced = *built;
    timer.add("bvh", traced.buildSeconds());
    timer.add("bvh wait", waited);  // of the build above, most of it beside the load

    FramePlan plan = planFrames(args.frames, scene.camera.turntable, outputOptions(args));
    useAnimation(plan, loaded.animation);
    std::size_t kept = 0, refits = 0, rebuilds = 0;
    double refitSeconds = 0.0;
    const TilePlan tile = planTile(args.tile, scene.image.width, scene.image.height);
    const bool bareMesh = isMeshFile(args.scene.scene);
    RenderOptions options;
    options.threads = args.threads;
    options.clampSamples = !isFloatFormat(args.output);
    options.cancel = &interruptFlag();
    options.window = tile.window;
    RenderStats total;
    double passesSeconds = 0.0, writeSeconds = 0.0, writePassesSeconds = 0.0, strokeSeconds = 0.0, writeSvgSeconds = 0.0;
    // The first frame rendered, for the warnings about what the camera sees.
    Scene warned;
    Image warnedImage;
    Scene frameScene = scene;
    std::vector<std::string> patterns{args.output};
    if (!args.aov.empty()) patterns.push_back(args.aov);
    if (!args.svg.empty()) patterns.push_back(args.svg);
    runFrames(plan, args.frames.skipExisting, patterns, [&](int frame, const std::vector<std::string>& paths, const std::string& label) {
        applyFrame(plan, frame, scene, bareMesh, frameScene);
        if (plan.animation) {
            // Only node transforms move: the kept BVH is refit to them, never built again.
            const auto updateStart = std::chrono::steady_clock::now();
            const TraceUpdate update = built->update(frameScene, &interruptFlag());
            kept += update == TraceUpdate::Kept;
            refits += update == TraceUpdate::Refit;
            rebuilds += update == TraceUpdate::Rebuilt;
            refitSeconds += secondsSince(updateStart);
        }
        for (const std::string& path : paths) refuseToOverwriteInputs(path, scene);
        options.progress = ProgressLine::fraction(plan.sequence ? label + ", tracing" : "tracing");
        RenderStats stats;
        Image framebuffer;
        AovFrame passes;  // with --aov: the passes, written from the render's records (aovs.hpp)
        const auto traceStart = std::chrono::steady_clock::now();
        if (args.aov.empty())
            framebuffer = render(frameScene, traced, options, &stats);
        else
            passes = renderAovFrame(frameScene, traced, options, &stats, AovRecords::AsFile);  // the passes only go to files
        const Image& color = args.aov.empty() ? framebuffer : passes.color();
        ProgressLine::clear();
        if (!args.aov.empty()) passesSeconds += secondsSince(traceStart) - stats.seconds;
        total.seconds += stats.seconds;
        total.lineSeconds += stats.lineSeconds;
        total.primaryRays += stats.primaryRays;
        total.shadowRays += stats.shadowRays;
        total.lineRays += stats.lineRays;
        throwIfInterrupted();

        const auto writeStart = std::chrono::steady_clock::now();
        const std::string identity = tile.tiled ? renderIdentity(command, args.scene.scene, frameScene, plan.sequence ? frame : 0) : "";
        if (tile.tiled)
            writeTileImage(color, tile, identity, paths[0], imageEncoding(frameScene));
        else
            writeImage(color, paths[0], imageEncoding(frameScene));
        writeSeconds += secondsSince(writeStart);
        if (!args.aov.empty()) {
            const auto passesStart = std::chrono::steady_clock::now();
            if (tile.tiled)
                writeTilePasses(passes.takePasses(), tile, identity, paths[1]);
            else
                passes.writePasses(paths[1]);
            writePassesSeconds += secondsSince(passesStart);
            framebuffer = passes.takeColor();
        }
        if (!args.svg.empty()) {
            StrokeStats strokeStats;
            const std::vector<Stroke> strokes = visibleStrokes(frameScene, traced, options, &strokeStats);
            strokeSeconds += strokeStats.seconds;
            const auto svgStart = std::chrono::steady_clock::now();
            writeSvg(frameScene, strokes, paths.back());
            writeSvgSeconds += secondsSince(svgStart);
            if (args.scene.verbose)
                std::fprintf(stderr, "celray: svg: %zu edges in %zu chains, %zu occlusion rays, %zu strokes\n", strokeStats.edges,
                             strokeStats.chains, strokeStats.rays, strokes.size());
        }
        if (warnedImage.width == 0 && !tile.tiled) {  // a tile's frame is unrendered beyond its band
            warned = frameScene;
            warnedImage = std::move(framebuffer);
        }
    });
    const RenderStats& stats = total;
    if (plan.animation) timer.add("bvh refit", refitSeconds);
    timer.add("trace", stats.seconds - stats.lineSeconds);
    if (!args.aov.empty()) timer.add("passes", passesSeconds);
    if (stats.lineSeconds > 0.0) timer.add("lines", stats.lineSeconds);
    timer.add("write", writeSeconds);
    if (!args.aov.empty()) timer.add("write passes", writePassesSeconds);
    if (!args.svg.empty()) {
        timer.add("svg strokes", strokeSeconds);
        timer.add("write svg", writeSvgSeconds);
    }
    const auto checkStart = std::chrono::steady_clock::now();
    if (warnedImage.width > 0) printWarnings(viewWarnings(warned, traced, warnedImage));
    timer.add("view check", secondsSince(checkStart));
    timer.print(args.scene.verbose);
    if (args.scene.verbose && plan.animation)
        std::fprintf(stderr, "celray: animation \"%s\" (%.3g s) at %g fps: bvh built once, %zu refits, %zu kept, %zu rebuilds\n",
                     printable(plan.animation->name).c_str(), plan.animation->duration, plan.fps, refits, kept, rebuilds);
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
    command->add_option("--aov", args->aov,
                        "also write the render passes (depth, normal, toon bands, lines, ids, Cryptomatte) to this multi-layer .exr; "
                        "image.aovs in the scene picks which (default: all)");
    command->add_option("--svg", args->svg,
                        "also write the visible lines as vector strokes to this .svg: contour, crease, border and material edges "
                        "of the meshes, one group per kind, width and colour from the line style");
    command->add_option("--threads", args->threads, "worker threads (default: all cores); the image does not depend on it")
        ->check(CLI::Range(0, 4096));
    command->add_option("--quality", args->quality, "BVH build quality: low (default: the fastest build, and the fastest still overall), medium or high");
    addFrameArguments(*command, args->frames);
    addTileArguments(*command, args->tile);
    command->callback([args, command, &exitCode] { exitCode = runRender(*args, *command); });
}

}  // namespace celray::cli
