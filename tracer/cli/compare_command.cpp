#include "toon/base/timing.hpp"
#include "tracer/cli/commands.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <celray/compare.hpp>
#include "toon/raster/gl_platform_names.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/usage_error.hpp"
#include "tracer/compare/percent.hpp"
#include <celray/error.hpp>

namespace celray::cli {

namespace {

struct CompareArguments {
    SceneArguments scene;
    std::string output;
    std::string shaders;
    std::string traceScene;
    std::string platform = "auto";
    int threads = 0;
    int tolerance = 1;
    float bandEpsilon = kDefaultBandEpsilon;
    float silhouetteEpsilon = kDefaultSilhouetteEpsilon;
};

// The output folder may be new (its parent must exist), never a file.
void prepareOutputFolder(const std::string& folder) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) throw fileError(folder, "exists and is not a folder");
    if (fs::is_directory(folder, ec)) return;
    fs::path parent = fs::path(folder).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec)) throw fileError(folder, "the folder " + parent.string() + " does not exist");
    if (!fs::create_directory(folder, ec) && !fs::is_directory(folder))
        throw fileError(folder, "cannot create the folder (" + ec.message() + ")");
}

int runCompare(const CompareArguments& args) {
    GlPlatform platform;
    if (!parseGlPlatform(args.platform, platform)) throw UsageError("--gl-platform " + args.platform + ": expected auto, device or surfaceless");
    if (args.tolerance < 0 || args.tolerance > 255) throw UsageError("--tolerance " + std::to_string(args.tolerance) + ": expected 0..255 levels");
    if (!(args.bandEpsilon >= 0.0f && args.bandEpsilon < 1.0f) || !(args.silhouetteEpsilon >= 0.0f && args.silhouetteEpsilon < 1.0f))
        throw UsageError("--band-epsilon and --silhouette-epsilon must be in [0, 1)");
    const auto start = std::chrono::steady_clock::now();
    StageTimer timer;
    LoadedScene loaded = loadSceneWithArguments(args.scene, timer);
    LoadedScene tracedLoaded;
    if (!args.traceScene.empty()) {
        SceneArguments traceArgs = args.scene;
        traceArgs.scene = args.traceScene;
        tracedLoaded = loadSceneWithArguments(traceArgs, timer);
    }
    const Scene& rasterScene = loaded.scene;
    const Scene& traceScene = args.traceScene.empty() ? loaded.scene : tracedLoaded.scene;
    prepareOutputFolder(args.output);
    for (const char* file : {"raster.png", "trace.png", "diff.png", "side_by_side.png", "report.json", "report.html"}) {
        const std::string path = (std::filesystem::path(args.output) / file).string();
        refuseToOverwriteInputs(path, rasterScene);
        refuseToOverwriteInputs(path, traceScene);
    }

    CompareOptions options;
    options.raster.platform = platform;
    options.raster.shaderFolder = args.shaders;
    options.threads = args.threads;
    options.tolerance = args.tolerance;
    options.bandEpsilon = args.bandEpsilon;
    options.silhouetteEpsilon = args.silhouetteEpsilon;
    options.cancel = &interruptFlag();
    options.traceProgress = ProgressLine::fraction("tracing");
    if (args.scene.verbose)
        options.log = [](const std::string& line) {
            ProgressLine::note(line);
        };
    CompareResult result = compareScenes(rasterScene, traceScene, options);
    ProgressLine::clear();
    writeCompareReport(args.output, result);
    for (const std::string& note : result.run.notes) ProgressLine::note("note: " + note);
    timer.print(args.scene.verbose);

    const CompareMetrics& m = result.analysis.metrics;
    char psnr[32] = "inf (identical)";
    if (std::isfinite(m.psnr)) std::snprintf(psnr, sizeof psnr, "%.2f dB", m.psnr);
    // percentOf: never "100.000 %" while a pixel is outside.
    std::printf("celray: compare %s: %s identical, %s within 1/255, max %d/255, PSNR %s, coverage IoU %.5f, "
                "silhouette IoU %.5f, unexplained %zu -> %s\n",
                traceScene.source.c_str(), percentOf(m.identical, m.pixels, 3).c_str(),
                percentOf(m.withinOneLevel, m.pixels, 3).c_str(), m.maxAbsDiff,
                psnr, m.coverageIoU, m.silhouetteIoU, m.unexplained(),
                (std::filesystem::path(args.output) / "report.html").string().c_str());
    if (args.scene.verbose) std::fprintf(stderr, "celray: compare took %.3f s\n", secondsSince(start));
    return result.passed() ? 0 : 1;
}

}  // namespace

void addCompareCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<CompareArguments>();
    CLI::App* command = app.add_subcommand(
        "compare", "render a scene with the raster version and the tracer, explain every differing pixel (exit 1 if any is unexplained)");
    addSceneArguments(*command, args->scene);
    command->add_option("-o,--output", args->output,
                        "folder for raster.png, trace.png, diff.png, side_by_side.png, report.json, report.html (created if missing)")
        ->required();
    command->add_option("--raster-shaders", args->shaders, "folder with your own phong.vert and phong.frag to compare against");
    command->add_option("--trace-scene", args->traceScene, "trace this scene file instead (same image size): compare two configurations");
    command->add_option("--gl-platform", args->platform, "EGL route: auto, device or surfaceless");
    command->add_option("--threads", args->threads, "tracer threads (default: all cores)")->check(CLI::Range(0, 4096));
    command->add_option("--tolerance", args->tolerance, "8-bit levels within which a difference is rounding (default 1)");
    command->add_option("--band-epsilon", args->bandEpsilon, "|intensity - threshold| counted as a band boundary (default 1e-3)");
    command->add_option("--silhouette-epsilon", args->silhouetteEpsilon, "|N.V - threshold| counted as a silhouette boundary (default 1e-3)");
    command->callback([args, &exitCode] { exitCode = runCompare(*args); });
}

}  // namespace celray::cli
