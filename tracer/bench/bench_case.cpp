#include "tracer/bench/bench_case.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <set>
#include <vector>

#include <sys/resource.h>

#include "tracer/embree/primary_traversal.hpp"
#include "tracer/bench/passes_frame.hpp"
#include "tracer/bench/process_memory.hpp"
#include "tracer/embree/renderer.hpp"
#include "tracer/embree/worker_count.hpp"
#include "toon/mesh/repair/mesh_topology.hpp"
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include "toon/mesh/repair/vertex_normals.hpp"
#include "toon/base/timing.hpp"

namespace celray::bench {

namespace {


std::string ofTotal(const char* what, int i, int n) { return std::string(what) + " " + std::to_string(i + 1) + "/" + std::to_string(n); }

std::vector<const TriangleMesh*> distinctMeshes(const Scene& scene) {
    std::vector<const TriangleMesh*> meshes;
    std::set<const TriangleMesh*> seen;
    for (const SceneObject& object : scene.objects)
        if (seen.insert(object.mesh.get()).second) meshes.push_back(object.mesh.get());
    return meshes;
}

// The frame stages of one repetition, interleaved so that a slow moment of the machine spreads
// over all of them instead of falling on one.
struct FrameSamples {
    std::vector<double> single, limit, render, renderReused, shadows, limitOne, limitTwo, renderOne, renderTwo;
    std::vector<double> singleCpu, limitCpu, renderCpu, shadowsCpu;
    std::vector<double> lines, linesCpu;
    std::vector<double> general, generalCpu;
    std::vector<double> plainFrame, passesFrame, plainFrameCpu, passesFrameCpu;
    std::vector<double> textured[2], untextured[2], texturedCpu[2], untexturedCpu[2];  // 1 and 3x3 samples
};

double processCpuSeconds() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Runs a frame, adds its wall time (as the frame reports it) and the CPU time around it.
template <typename Frame>
void timed(std::vector<double>& wall, std::vector<double>& cpu, Frame&& frame) {
    const double before = processCpuSeconds();
    wall.push_back(frame());
    cpu.push_back(processCpuSeconds() - before);
}

// One frame of `scene` on `threads` threads: the render's own seconds (RenderStats::seconds).
double frameSeconds(const Scene& scene, const TraceScene& traced, int threads, RenderStats* keep = nullptr) {
    RenderOptions options;
    options.threads = threads;
    RenderStats stats;
    render(scene, traced, options, &stats);
    if (keep) *keep = stats;
    return stats.seconds;
}

// Shadows are the scene's setting; the bench times the same geometry with and without them.
double renderSeconds(const Scene& scene, const TraceScene& traced, int threads, bool shadows, RenderStats* keep = nullptr) {
    Scene withShadows = scene;
    withShadows.shadows = shadows;
    return frameSeconds(withShadows, traced, threads, keep);
}

// The frame with feature lines of every kind at the 2 px, the seed's N.V line left on.
double linesSeconds(const Scene& scene, const TraceScene& traced, int threads, RenderStats* keep) {
    Scene withLines = scene;
    withLines.lines.enabled = true;
    withLines.lines.width = 2.0f;
    withLines.lines.kinds = kLineAllKinds;
    for (SceneObject& object : withLines.objects) object.lines.reset();
    return frameSeconds(withLines, traced, threads, keep);
}

// The frame shaded by the general model (the "cel" preset's bands, softness, shadow tint,
// highlight and rim) without its feature lines: the model's cost against the seed's frame.
double generalSeconds(const Scene& scene, const TraceScene& traced, int threads) {
    Scene general = scene;
    general.toon = presetByName("cel");
    general.toon.featureLines = false;
    return frameSeconds(general, traced, threads);
}

// The scene with every material's texture taken away: the same frame, untextured. Null when no
// material has one (a generated sphere has no texture coordinates anyway).
std::unique_ptr<Scene> untexturedScene(const Scene& scene) {
    auto bare = std::make_unique<Scene>(scene);
    bool any = false;
    auto strip = [&](Material& m) {
        any = any || !m.diffuseTexture.empty();
        m.diffuseTexture = TextureRef{};
    };
    for (SceneObject& object : bare->objects) {
        strip(object.material);
        for (Material& m : object.materials) strip(m);
    }
    return any ? std::move(bare) : nullptr;
}

// One frame of the scene at samples x samples per pixel.
double samplesSeconds(const Scene& scene, const TraceScene& traced, int threads, int samples) {
    Scene sampled = scene;
    sampled.image.samples = samples;
    return frameSeconds(sampled, traced, threads);
}

}  // namespace

BenchCase runBenchCase(const std::string& path, const std::string& label, const BenchOptions& options) {
    BenchCase out;
    out.label = label;
    out.source = path;
    auto stage = [&](const std::string& what) {
        if (options.progress) options.progress(what);
    };
    SceneLoadOptions loadOptions;
    loadOptions.width = options.width;
    loadOptions.height = options.height;
    loadOptions.recomputeNormals = options.recomputeNormals;
    loadOptions.weld = options.weld;
    loadOptions.smoothAngle = options.smoothAngle;

    resetPeakMemory();
    out.baselineBytes = sampleMemory().residentBytes;
    std::vector<double> load, normals, bvh;
    LoadedScene loaded;
    std::unique_ptr<TraceScene> traced;
    const int setupRepeat = std::max(1, options.setupRepeat);
    for (int r = 0; r < setupRepeat; ++r) {
        traced.reset();
        loaded = LoadedScene{};  // the previous repetition's arrays are gone before the next load
        stage(ofTotal("load", r, setupRepeat));
        LoadedScene fresh = loadSceneFile(path, loadOptions);
        validateScene(fresh.scene);
        load.push_back(fresh.loadSeconds);
        normals.push_back(fresh.normalSeconds);
        stage(ofTotal("bvh", r, setupRepeat));
        auto built = std::make_unique<TraceScene>(fresh.scene, options.build);
        bvh.push_back(built->buildSeconds());
        if (r == 0) out.setupPeakBytes = sampleMemory().peakBytes;
        loaded = std::move(fresh);
        traced = std::move(built);
    }
    out.load = summarize(load);
    out.normals = summarize(normals);
    out.bvh = summarize(bvh);
    const Scene& scene = loaded.scene;
    out.triangles = loaded.triangles;
    out.width = scene.image.width;
    out.height = scene.image.height;
    out.threads = arenaConcurrency(options.threads);  // the threads that ran, not those asked for
    out.embreeBytes = traced->embreeBytes();
    out.embreePeakBytes = traced->embreePeakBytes();

    // Two parts of the setup the loader's times include or skip, timed on their own.
    stage("normals, topology");
    for (const TriangleMesh* mesh : distinctMeshes(scene)) {
        out.meshBytes += mesh->positions.size() * sizeof(glm::vec3) + mesh->normals.size() * sizeof(glm::vec3) +
                         mesh->triangles.size() * sizeof(glm::uvec3);
        std::error_code missing;  // a mesh made in code has no file
        const std::uintmax_t fileBytes = std::filesystem::file_size(mesh->source, missing);
        if (!missing) out.meshFileBytes += std::size_t(fileBytes);
        auto start = std::chrono::steady_clock::now();
        const std::vector<glm::vec3> computed = computeVertexNormals(mesh->positions, mesh->triangles);
        out.normalsComputed += secondsSince(start);
        start = std::chrono::steady_clock::now();
        summarizeTopology(mesh->positions, mesh->triangles);
        out.topology += secondsSince(start);
    }

    FrameSamples s;
    Framebuffer kept;
    const PassesFrame passesFrame;
    const std::unique_ptr<Scene> untextured = untexturedScene(scene);
    const int repeat = std::max(1, options.repeat);
    for (int r = 0; r < repeat; ++r) {
        stage(ofTotal("frames", r, repeat));
        timed(s.single, s.singleCpu, [&] { return tracePrimaryRays(scene, *traced, TraversalMode::Single, options.threads).seconds; });
        timed(s.limit, s.limitCpu, [&] { return tracePrimaryRays(scene, *traced, TraversalMode::Packet16, options.threads).seconds; });
        RenderStats stats;
        timed(s.render, s.renderCpu, [&] { return renderSeconds(scene, *traced, options.threads, false, &stats); });
        out.primaryRays = stats.primaryRays;
        RenderOptions reuse;
        reuse.threads = options.threads;
        renderInto(scene, *traced, reuse, kept, {}, &stats);
        s.renderReused.push_back(stats.seconds);
        timed(s.shadows, s.shadowsCpu, [&] { return renderSeconds(scene, *traced, options.threads, true, &stats); });
        out.shadowRays = stats.shadowRays;
        timed(s.lines, s.linesCpu, [&] { return linesSeconds(scene, *traced, options.threads, &stats); });
        out.lineRays = stats.lineRays;
        timed(s.general, s.generalCpu, [&] { return generalSeconds(scene, *traced, options.threads); });
        if (untextured) {
            for (const int samples : {1, 3}) {
                const int k = samples == 1 ? 0 : 1;
                timed(s.textured[k], s.texturedCpu[k], [&] { return samplesSeconds(scene, *traced, options.threads, samples); });
                timed(s.untextured[k], s.untexturedCpu[k], [&] { return samplesSeconds(*untextured, *traced, options.threads, samples); });
            }
        }
        s.limitOne.push_back(tracePrimaryRays(scene, *traced, TraversalMode::Packet16, 1).seconds);
        s.limitTwo.push_back(tracePrimaryRays(scene, *traced, TraversalMode::Packet16, 2).seconds);
        s.renderOne.push_back(renderSeconds(scene, *traced, 1, false));
        s.renderTwo.push_back(renderSeconds(scene, *traced, 2, false));
        timed(s.plainFrame, s.plainFrameCpu, [&] { return passesFrame.plain(scene, *traced, options.threads); });
        timed(s.passesFrame, s.passesFrameCpu, [&] { return passesFrame.passes(scene, *traced, options.threads); });
    }
    out.single = summarize(s.single);
    out.limit = summarize(s.limit);
    out.render = summarize(s.render);
    out.renderReused = summarize(s.renderReused);
    out.shadows = summarize(s.shadows);
    out.singleCpu = summarize(s.singleCpu);
    out.limitCpu = summarize(s.limitCpu);
    out.renderCpu = summarize(s.renderCpu);
    out.shadowsCpu = summarize(s.shadowsCpu);
    out.lines = summarize(s.lines);
    out.linesCpu = summarize(s.linesCpu);
    out.general = summarize(s.general);
    out.generalCpu = summarize(s.generalCpu);
    for (int k = 0; k < 2; ++k) {
        out.textured[k] = summarize(s.textured[k]);
        out.untextured[k] = summarize(s.untextured[k]);
        out.texturedCpu[k] = summarize(s.texturedCpu[k]);
        out.untexturedCpu[k] = summarize(s.untexturedCpu[k]);
    }
    out.limitOne = summarize(s.limitOne);
    out.limitTwo = summarize(s.limitTwo);
    out.renderOne = summarize(s.renderOne);
    out.renderTwo = summarize(s.renderTwo);
    out.plainFrame = summarize(s.plainFrame);
    out.passesFrame = summarize(s.passesFrame);
    out.plainFrameCpu = summarize(s.plainFrameCpu);
    out.passesFrameCpu = summarize(s.passesFrameCpu);

    if (options.raster) {
        stage("raster");
        out.raster = timeRasterFrame(scene, repeat);
    } else {
        out.raster.reason = "not measured (--no-raster)";
    }
    out.peakBytes = sampleMemory().peakBytes;
    return out;
}

}  // namespace celray::bench
