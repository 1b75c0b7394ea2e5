#include "tracer/cli/commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include <unistd.h>

#include "tracer/bench/bench_report.hpp"
#include "tracer/bench/bench_series.hpp"
#include "tracer/bench/build_matrix.hpp"
#include "tracer/bench/startup_bench.hpp"
#include "tracer/cli/command_support.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/usage_error.hpp"
#include "tracer/embree/bvh/build_quality_names.hpp"
#include <celray/image_file.hpp>
#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include "toon/base/atomic_file.hpp"

namespace celray::cli {

namespace {

constexpr const char* kDefaultSeries = "10k,100k,1m,10m";

struct BenchArguments {
    std::string scene;
    std::string series;
    std::string size;
    int repeat = 5;
    int setupRepeat = 3;
    int threads = 0;
    std::string quality = "low";
    bool notRobust = false;
    bool compact = false;
    bool noRaster = false;
    bool recomputeNormals = false;
    bool weld = false;
    std::optional<float> smoothAngle;
    bool explore = false;
    bool noStartup = false;
    std::string csv;   // written only where asked: a run leaves nothing in the working folder
    std::string plot;
    std::string meshes;
    std::size_t instances = 0;
};

void checkOutputFolder(const std::string& path, const char* option) {
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
        throw Error(std::string(option) + " " + path + ": the folder " + folder.string() + " does not exist");
}

// The 1-minute load average: a bench on a machine others use says how busy it was.
std::string loadAverage() {
    std::FILE* file = std::fopen("/proc/loadavg", "r");
    if (!file) return "?";
    char text[32] = {};
    const int got = std::fscanf(file, "%31s", text);
    std::fclose(file);
    return got == 1 ? text : "?";
}

bench::BenchOptions benchOptions(const BenchArguments& args, const std::string& prefix) {
    bench::BenchOptions options;
    if (!args.size.empty()) parseSize(args.size, options.width, options.height);
    options.repeat = args.repeat;
    options.setupRepeat = args.setupRepeat;
    options.threads = args.threads;
    if (!parseBuildQuality(args.quality, options.build.quality)) throw UsageError("--quality " + args.quality + ": expected low, medium or high");
    options.build.robust = !args.notRobust;
    options.build.compact = args.compact;
    options.raster = !args.noRaster;
    options.recomputeNormals = args.recomputeNormals;
    options.weld = args.weld;
    options.smoothAngle = args.smoothAngle;
    options.progress = [prefix](const std::string& stage) {
        throwIfInterrupted();
        ProgressLine::show("bench " + prefix + ": " + stage);
    };
    return options;
}

int runExplore(const BenchArguments& args, const std::string& path) {
    bench::BenchOptions options = benchOptions(args, "explore");
    SceneLoadOptions load;
    load.width = options.width;
    load.height = options.height;
    load.recomputeNormals = options.recomputeNormals;
    load.weld = options.weld;
    load.smoothAngle = options.smoothAngle;
    LoadedScene loaded = loadSceneFile(path, load);
    validateScene(loaded.scene);
    const bench::Exploration exploration = bench::explore(loaded.scene, options.build, options.repeat, options.threads, options.progress);
    ProgressLine::note("explore: " + std::to_string(loaded.triangles) + " triangles, " + std::to_string(loaded.scene.image.width) + "x" +
                  std::to_string(loaded.scene.image.height));
    std::fputs(bench::formatExploration(exploration).c_str(), stdout);
    return 0;
}

// What a series run will do and roughly how long it takes, said before it starts. The model is
// fitted to this project's 2-core machine (tracer/bench/README.md's table): per case 0.15 us per triangle to
// write the sphere and 0.8 us per triangle for each load and build, plus per timed frame ~0.4 s at
// 1080p and 0.25 us per triangle; a rough guide, not a promise.
std::string announcement(const std::vector<std::size_t>& counts, int width, int height, int repeat, int setupRepeat) {
    double seconds = 3.0, triangles = 0.0;
    const double pixels = double(width) * double(height) / (1920.0 * 1080.0);
    std::string list;
    for (std::size_t count : counts) {
        const double t = double(count);
        seconds += setupRepeat * 0.8e-6 * t + 0.15e-6 * t + repeat * (0.4 * pixels + 0.25e-6 * t);
        triangles = std::max(triangles, t);
        list += (list.empty() ? "" : ", ") + bench::countLabel(count);
    }
    // About 150 bytes a triangle at the peak (mesh arrays, Embree's build, tracer/bench/README.md's table).
    const std::string memory =
        triangles >= 5e6 ? " and " + std::to_string(int(std::ceil(triangles * 150.0 / 1e8)) * 100) + " MB of memory at the largest" : "";
    char text[400];
    std::snprintf(text, sizeof text,
                  "bench: the generated sphere series %s triangles at %dx%d, %d timed frames and %d loads per stage: "
                  "roughly %.0f s%s; Ctrl-C stops it and leaves nothing behind",
                  list.c_str(), width, height, repeat, setupRepeat, std::ceil(seconds / 5.0) * 5.0,
                  memory.c_str());
    return text;
}

// Start-up and image writing, beside the trace (tracer/bench/startup_bench.hpp): this program run
// again from outside, and a render of the first case written to PNG and EXR.
void printStartupRows(const BenchArguments& args, const std::string& firstCase) {
    ProgressLine::show("bench: start-up and image writing");
    int width = 0, height = 0;
    if (!args.size.empty()) parseSize(args.size, width, height);
    const bench::ScratchFolder scratch;
    const bench::StartupRows rows = bench::measureStartup(std::filesystem::read_symlink("/proc/self/exe").string(), firstCase,
                                                          width, height, scratch.path(), std::max(args.repeat, 5), throwIfInterrupted,
                                                          &interruptFlag());
    std::fputs(bench::formatStartupRows(rows).c_str(), stdout);
}

int runBench(const BenchArguments& args) {
    if (args.repeat < 1 || args.setupRepeat < 1) throw UsageError("--repeat and --setup-repeat must be at least 1");
    checkSmoothAngle(args.smoothAngle);
    // The cases: the scene given, else the generated series (default 1920x1080).
    struct Input {
        std::string path, label;
    };
    std::vector<Input> inputs;
    std::unique_ptr<bench::ScratchFolder> scratch;
    BenchArguments effective = args;
    if (!args.scene.empty() && !args.series.empty()) throw UsageError("give either a scene or --series, not both");
    if (args.instances > 0 && (!args.scene.empty() || !args.series.empty()))
        throw UsageError("--instances is a case of its own: give no scene or --series with it");
    if (args.instances > 0) {
        std::string folder = args.meshes;
        if (folder.empty()) {
            scratch = std::make_unique<bench::ScratchFolder>();
            folder = scratch->path();
        } else if (!std::filesystem::is_directory(folder)) {
            throw Error("--meshes " + folder + ": not a folder");
        }
        inputs.push_back({bench::writeInstanceScene(folder, args.instances), bench::countLabel(args.instances) + " objects"});
    } else if (!args.scene.empty()) {
        inputs.push_back({args.scene, std::filesystem::path(args.scene).filename().string()});
    } else {
        if (effective.size.empty()) effective.size = "1920x1080";
        std::vector<std::size_t> counts;
        try {
            counts = bench::parseSeries(args.series.empty() ? kDefaultSeries : args.series);
        } catch (const Error& e) {
            throw UsageError(e.what());  // the library names the option; to the command line it is a usage error
        }
        int width = 0, height = 0;
        parseSize(effective.size, width, height);
        ProgressLine::note(announcement(counts, width, height, args.repeat, args.setupRepeat));
        std::string folder = args.meshes;
        if (folder.empty()) {
            scratch = std::make_unique<bench::ScratchFolder>();
            folder = scratch->path();
        } else if (!std::filesystem::is_directory(folder)) {
            throw Error("--meshes " + folder + ": not a folder");
        }
        for (std::size_t count : counts) {
            throwIfInterrupted();
            ProgressLine::show("bench writing the " + bench::countLabel(count) + "-triangle sphere");
            inputs.push_back({bench::writeSeriesMesh(folder, count).path, bench::countLabel(count)});
        }
    }
    if (args.explore) {
        if (inputs.size() != 1) throw UsageError("--explore measures one scene: give a scene or a --series of one size");
        return runExplore(effective, inputs.front().path);
    }
    if (!args.csv.empty()) checkOutputFolder(args.csv, "--csv");
    if (!args.plot.empty()) checkWritableImagePath(args.plot);

    const std::string loadBefore = loadAverage();
    std::vector<bench::BenchCase> cases;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const std::string prefix = inputs[i].label + " [" + std::to_string(i + 1) + "/" + std::to_string(inputs.size()) + "]";
        cases.push_back(bench::runBenchCase(inputs[i].path, inputs[i].label, benchOptions(effective, prefix)));
        const bench::BenchCase& c = cases.back();
        char summary[256];
        std::snprintf(summary, sizeof summary, "bench %s: %zu triangles, render %.1f ms, limit %.1f ms, raster %s", c.label.c_str(),
                      c.triangles, c.render.median * 1e3, c.limit.median * 1e3,
                      c.raster.available ? (std::to_string(int(c.raster.frameSeconds * 1e3 + 0.5)) + " ms").c_str()
                                         : ("n/a (" + c.raster.reason + ")").c_str());
        ProgressLine::note(summary);
    }
    std::fputs(bench::formatTable(cases, args.scene.empty()).c_str(), stdout);
    if (!args.noStartup) printStartupRows(effective, inputs.front().path);
    for (const bench::BenchCase& c : cases) {
        if (c.raster.available) {
            std::printf("raster: %s\n", c.raster.device.c_str());
            break;
        }
    }
    const std::string load = "load average " + loadBefore + " at the start, " + loadAverage() + " at the end, on " +
                             std::to_string(std::thread::hardware_concurrency()) + " cores";
    std::printf("bvh: %s%s%s; %d threads; median of %d frames, %d loads and builds; %s\n", args.quality.c_str(),
                args.notRobust ? "" : ", robust", args.compact ? ", compact" : "", cases.front().threads, args.repeat,
                args.setupRepeat, load.c_str());
    std::fflush(stdout);
    if (!args.csv.empty()) {
        writeTextFile(args.csv, bench::formatCsv(cases));
        ProgressLine::note("wrote " + args.csv);
    }
    if (!args.plot.empty()) {
        // gnuplot reads the rows from a CSV file: a plot asked for alone gets one in a scratch
        // folder, removed with it, so only the files named on the command line are left.
        std::unique_ptr<bench::ScratchFolder> plotScratch;
        std::string rows = args.csv;
        if (rows.empty()) {
            plotScratch = std::make_unique<bench::ScratchFolder>();
            rows = plotScratch->path() + "/bench.csv";
            writeTextFile(rows, bench::formatCsv(cases));
        }
        const std::string problem = bench::writePlot(args.plot, rows, cases, load);
        ProgressLine::note(problem.empty() ? "wrote " + args.plot : "no plot: " + problem);
    }
    return 0;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<BenchArguments>();
    CLI::App* command = app.add_subcommand(
        "bench", "time every stage of a still against Embree's bare traversal of the same rays (--csv, --plot: also a CSV and a plot)");
    command->option_defaults()->always_capture_default();  // --help shows every default
    command->add_option("scene", args->scene, "scene or mesh file to measure (default: a generated sphere series)");
    command->add_option("--series", args->series, std::string("triangle counts of the generated series (default ") + kDefaultSeries + ")");
    command->add_option("--size", args->size, "image size WIDTHxHEIGHT (default: 1920x1080 for the series, the scene's own size otherwise)");
    command->add_option("--repeat", args->repeat, "timed frames per stage; the median is reported")->check(CLI::Range(1, 1000));
    command->add_option("--setup-repeat", args->setupRepeat, "loads and BVH builds per case")->check(CLI::Range(1, 100));
    command->add_option("--threads", args->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 4096));
    command->add_option("--quality", args->quality, "BVH build quality: low (the fastest for a still), medium or high");
    command->add_flag("--not-robust", args->notRobust, "build without RTC_SCENE_FLAG_ROBUST (faster; rays may slip through shared vertices)");
    command->add_flag("--compact", args->compact, "build with RTC_SCENE_FLAG_COMPACT");
    command->add_flag("--no-raster", args->noRaster, "skip the raster frame");
    command->add_flag("--recompute-normals", args->recomputeNormals, "ignore normals stored in mesh files");
    addNormalArguments(*command, args->weld, args->smoothAngle);
    command->add_flag("--explore", args->explore, "compare BVH build qualities and flags and Embree's traversal calls on one scene");
    command->add_flag("--no-startup", args->noStartup, "skip the start-up and image-write rows");
    command->add_option("--csv", args->csv, "CSV output, one row per case (default: none)");
    command->add_option("--plot", args->plot, "PNG plot of frame time against triangle count (default: none)");
    command->add_option("--instances", args->instances,
                        "measure N objects sharing one 9k-triangle sphere on a grid (one BVH for the mesh, an instance per object)")
        ->check(CLI::Range(std::size_t(1), std::size_t(1000000)));
    command->add_option("--meshes", args->meshes, "folder to write and keep the series meshes in (default: a temporary folder)");
    command->callback([args, &exitCode] { exitCode = runBench(*args); });
}

}  // namespace celray::cli
