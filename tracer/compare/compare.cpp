#include <celray/compare.hpp>

#include <chrono>
#include <cstdio>

#include "toon/raster/raster_renderer.hpp"
#include "tracer/compare/diff_images.hpp"
#include "tracer/compare/line_widths.hpp"
#include "tracer/compare/pixel_analysis.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include "toon/base/timing.hpp"

namespace celray {

namespace {


class Stages {
public:
    Stages(CompareRun& run, const std::function<void(const std::string&)>& log) : run_(run), log_(log) {}
    void add(const std::string& stage, double seconds, const std::string& detail = "") {
        run_.timings.emplace_back(stage, seconds);
        if (!log_) return;
        char line[96];
        std::snprintf(line, sizeof line, "%s %.3f s", stage.c_str(), seconds);
        log_(std::string(line) + (detail.empty() ? "" : " (" + detail + ")"));
    }

private:
    CompareRun& run_;
    const std::function<void(const std::string&)>& log_;
};

// The tracer's record is of the centre sample; with one sample per pixel that sample is the
// pixel, exactly where OpenGL samples. Colour is compared opaque, composited over
// image.background on both sides: a scene's "alpha": true is turned off for the comparison (the
// coverage is the silhouette classes' business, and the analysis reads RGB).
Scene comparableCopy(const Scene& scene, const char* side, std::vector<std::string>& notes) {
    Scene copy = scene;
    if (copy.image.samples != 1) {
        notes.push_back(std::string("the ") + side + "scene asks for " + std::to_string(copy.image.samples) + "x" +
                        std::to_string(copy.image.samples) + " samples; the comparison uses one per pixel on both sides");
        copy.image.samples = 1;
    }
    if (copy.image.alpha) {
        notes.push_back(std::string("the ") + side +
                        "scene asks for alpha; the comparison is of the opaque colour, over image.background on both sides");
        copy.image.alpha = false;
    }
    return copy;
}

// Per pixel, whether the surface either side sees first has a semi-transparent material: the
// colour there blends layers behind it (the "transparent layers" class). Empty without any.
std::vector<std::uint8_t> semiTransparentPixels(const Scene& scene, const std::vector<PixelRecord>& records,
                                                const raster::RasterProbe& probe) {
    bool any = false;
    for (const SceneObject& o : scene.objects) {
        any = any || o.material.opacity < 1.0f;
        for (const Material& m : o.materials) any = any || m.opacity < 1.0f;
    }
    if (!any) return {};
    const auto semi = [&](std::uint32_t object, std::uint32_t primitive) {
        if (object >= scene.objects.size()) return false;
        const SceneObject& o = scene.objects[object];
        const std::uint32_t slot = o.hasMaterialSlots() && primitive < o.mesh->materialSlots.size() ? o.mesh->materialSlots[primitive] : 0;
        return o.materialFor(slot).opacity < 1.0f;
    };
    std::vector<std::uint8_t> out(records.size(), 0);
    for (std::size_t i = 0; i < records.size() && i < probe.object.size(); ++i)
        out[i] = semi(records[i].object, records[i].primitive) || semi(probe.object[i], probe.primitive[i]);
    return out;
}

}  // namespace

CompareResult compareScenes(const Scene& rasterSceneIn, const Scene& traceSceneIn, const CompareOptions& options) {
    if (rasterSceneIn.image.width != traceSceneIn.image.width || rasterSceneIn.image.height != traceSceneIn.image.height)
        throw fileError(traceSceneIn.source, "compare: the traced scene is " + std::to_string(traceSceneIn.image.width) + "x" +
                                                 std::to_string(traceSceneIn.image.height) + " but the rastered one " +
                                                 std::to_string(rasterSceneIn.image.width) + "x" +
                                                 std::to_string(rasterSceneIn.image.height));
    validateScene(rasterSceneIn);
    if (&rasterSceneIn != &traceSceneIn) validateScene(traceSceneIn);
    CompareResult result;
    CompareRun& run = result.run;
    Stages stages(run, options.log);
    const bool sameScene = &rasterSceneIn == &traceSceneIn;
    const Scene rasterScene = comparableCopy(rasterSceneIn, sameScene ? "" : "rastered ", run.notes);
    std::vector<std::string> traceNotes;
    const Scene traceScene = comparableCopy(traceSceneIn, "traced ", sameScene ? traceNotes : run.notes);
    run.rasterSource = rasterScene.source;
    run.traceSource = traceScene.source;
    run.width = traceScene.image.width;
    run.height = traceScene.image.height;
    run.shadows = traceScene.shadows;
    for (const SceneObject& o : traceScene.objects) run.triangles += o.mesh ? o.mesh->triangleCount() : 0;
    run.settings.rasterToon = rasterScene.toon;
    run.settings.traceToon = traceScene.toon;
    run.settings.bandEpsilon = options.bandEpsilon;
    run.settings.silhouetteEpsilon = options.silhouetteEpsilon;
    run.settings.depthTolerance = options.depthTolerance;
    run.settings.tolerance = options.tolerance;
    if (rasterScene.shadows)
        run.notes.push_back("shadows are on: the tracer casts them, the seed's raster program does not; shadowed pixels are their own class");

    // The raster side.
    RasterOptions rasterOptions = options.raster;
    rasterOptions.probe = true;
    raster::RasterRenderer renderer(rasterScene, rasterOptions);
    const raster::RasterSetup& setup = renderer.setup();
    run.device = renderer.deviceDescription();
    run.colorProgram = setup.colorProgram;
    run.probeProgram = setup.probeProgram;
    run.notes.insert(run.notes.end(), setup.notes.begin(), setup.notes.end());
    stages.add("raster context", setup.contextSeconds, run.device);
    stages.add("raster compile", setup.compileSeconds, run.colorProgram);
    stages.add("raster upload", setup.uploadSeconds);
    raster::RasterFrame frame = renderer.render();
    stages.add("raster frame", frame.drawSeconds + frame.readSeconds);
    const raster::RasterProbe probe = renderer.renderProbe();
    stages.add("raster probe", probe.seconds);
    result.raster = std::move(frame.image);

    // The traced side.
    BuildOptions build;
    build.cancel = options.cancel;
    const TraceScene traced(traceScene, build);
    stages.add("bvh", traced.buildSeconds());
    RenderOptions renderOptions;
    renderOptions.threads = options.threads;
    renderOptions.progress = options.traceProgress;
    renderOptions.cancel = options.cancel;
    RenderStats stats;
    FramebufferOptions records;
    records.keepRecords = true;
    const Framebuffer framebuffer = renderFramebuffer(traceScene, traced, renderOptions, records, &stats);
    stages.add("trace", stats.seconds);
    result.trace = toImage8(framebuffer.image(), 3);

    const auto start = std::chrono::steady_clock::now();
    std::vector<const TriangleMesh*> meshes;
    for (const SceneObject& o : traceScene.objects) meshes.push_back(o.mesh.get());
    result.analysis = analyzePixels(result.raster, probe, result.trace, framebuffer.records, run.settings, meshes,
                                    framebuffer.lineStrength, semiTransparentPixels(traceScene, framebuffer.records, probe));
    result.diff = makeDiffImage(result.trace, result.analysis.classes);
    result.sideBySide = makeSideBySide(result.raster, result.trace, result.diff);
    result.unexplained = result.analysis.metrics.unexplained();
    stages.add("analysis", secondsSince(start));
    const auto widthsStart = std::chrono::steady_clock::now();
    result.lineWidths = measureAllLineWidths(framebuffer);
    stages.add("line widths", secondsSince(widthsStart));
    return result;
}

}  // namespace celray
