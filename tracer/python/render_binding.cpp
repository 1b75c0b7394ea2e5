// render, render_passes and compare: the scene is copied while the GIL is held (meshes are shared, not copied),
// then the work runs with the GIL released (BackgroundWork), so another Python thread may change or
// render the scene meanwhile.
#include <cctype>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/compare.hpp>
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/raster.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include "tracer/python/background_work.hpp"
#include "tracer/python/bindings.hpp"
#include "tracer/python/image_binding.hpp"
#include "tracer/python/image_settings.hpp"
#include "tracer/python/scene_binding.hpp"
#include "tracer/python/trace_scene_binding.hpp"

namespace celray::python {

namespace {

void checkThreads(int threads, const std::string& what) {
    if (threads < 0 || threads > 4096) throw py::value_error(what + ": threads must be in 0..4096 (0: one per core), got " + std::to_string(threads));
}

RasterOptions rasterOptions(const py::object& shaders) {
    RasterOptions options;
    if (!shaders.is_none()) options.shaderFolder = shaders.cast<std::filesystem::path>().string();
    return options;
}

// What a traced render measured, for render(stats={}).
struct TraceStats {
    RenderStats render;
    double buildSeconds = 0.0;
    std::size_t triangles = 0, instances = 0;
};

void fillStats(const py::object& out, const TraceStats& t, double validateSeconds) {
    if (out.is_none()) return;
    py::dict stats = out.cast<py::dict>();
    stats["validate_seconds"] = validateSeconds;
    stats["build_seconds"] = t.buildSeconds;
    stats["render_seconds"] = t.render.seconds;
    stats["line_seconds"] = t.render.lineSeconds;
    stats["primary_rays"] = t.render.primaryRays;
    stats["shadow_rays"] = t.render.shadowRays;
    stats["line_rays"] = t.render.lineRays;
    stats["triangles"] = t.triangles;
    stats["instances"] = t.instances;
}

// The scene to render: the Python scene's copy with render's own output settings read over it,
// as the command line's --alpha and --filter override the file's.
Scene sceneWith(const PyScene& s, const py::object& alpha, const py::object& filter, const py::object& aovs) {
    Scene scene = s.scene;
    py::dict keys;
    keys["alpha"] = alpha;
    keys["filter"] = filter.is_none() ? py::object(py::none()) : filterBlock(filter);
    keys["aovs"] = aovs;
    readImageKeys(scene.image, scene.source, keys);
    return scene;
}

// A render through a kept TraceScene: refused when the scene's objects moved since it was built or
// updated, as it would draw them where they were.
template <typename Render>
void withTraced(PyTraceScene& kept, const Scene& scene, const std::string& what, TraceStats& stats, const Render& draw) {
    std::shared_lock<std::shared_mutex> shared(kept.lock);
    if (!kept.traced->matches(scene))
        throw Error(what + ": the scene's objects changed since `traced` was built or updated: call traced.update(scene) first");
    draw(*kept.traced);
    stats.buildSeconds = 0.0;  // nothing was built for this frame
    stats.triangles = kept.traced->triangleCount();
    stats.instances = kept.traced->instanceCount();
}

void checkStatsOut(const py::object& statsOut, const std::string& what) {
    if (!statsOut.is_none() && !py::isinstance<py::dict>(statsOut)) throw py::type_error(what + ": stats: expected None or a dict to fill");
}

py::array renderScene(const PyScene& s, const std::string& backend, int threads, const py::object& progress, const py::object& cancel,
                      bool clampSamples, const py::object& shaders, const py::object& statsOut, const py::object& alpha,
                      const py::object& filter, const py::object& keptArgument) {
    const std::string what = echoed(s.scene.source) + ": render";
    if (backend != "trace" && backend != "raster")
        throw py::value_error(what + ": backend '" + echoed(backend) + "': expected 'trace' or 'raster'");
    checkThreads(threads, what);
    const bool raster = backend == "raster";
    if (raster && !keptArgument.is_none()) throw py::value_error(what + ": traced is for the trace back end, not 'raster'");
    PyTraceScene* kept = keptArgument.is_none() ? nullptr : &tracedArgument(keptArgument, what);
    const RasterOptions rasterSettings = rasterOptions(shaders);
    checkStatsOut(statsOut, what);
    const Scene scene = sceneWith(s, alpha, filter, py::none());
    BackgroundWork background(progress, cancel, what);
    Image image;
    TraceStats stats;
    double validateSeconds = 0.0;
    background.run([&] {
        const auto start = std::chrono::steady_clock::now();
        validateScene(scene);
        validateSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (raster) {
            image = renderRaster(scene, rasterSettings);
            return;
        }
        RenderOptions options;
        options.threads = threads;
        options.clampSamples = clampSamples;
        options.progress = background.progressSink();
        options.cancel = background.cancelFlag();
        if (kept) {
            withTraced(*kept, scene, what, stats, [&](const TraceScene& t) { image = render(scene, t, options, &stats.render); });
            return;
        }
        // As `celray render` does: a build the cancel flag can stop, then the render.
        BuildOptions build;
        build.cancel = background.cancelFlag();
        const TraceScene traced(scene, build);
        image = render(scene, traced, options, &stats.render);
        stats.buildSeconds = traced.buildSeconds();
        stats.triangles = traced.triangleCount();
        stats.instances = traced.instanceCount();
    });
    fillStats(statsOut, stats, validateSeconds);
    return imageToArray(std::move(image));
}

py::dict renderPasses(const PyScene& s, int threads, const py::object& progress, const py::object& cancel, bool clampSamples,
                      const py::object& alpha, const py::object& filter, const py::object& aovs, const py::object& path,
                      const py::object& headerOut, const py::object& statsOut, const py::object& keptArgument) {
    const std::string what = echoed(s.scene.source) + ": render_passes";
    PyTraceScene* kept = keptArgument.is_none() ? nullptr : &tracedArgument(keptArgument, what);
    checkThreads(threads, what);
    checkStatsOut(statsOut, what);
    if (!headerOut.is_none() && !py::isinstance<py::dict>(headerOut)) throw py::type_error(what + ": header: expected None or a dict to fill");
    std::string target;
    if (!path.is_none()) {
        target = path.cast<std::filesystem::path>().string();
        std::string extension = std::filesystem::path(target).extension().string();
        for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (extension != ".exr") throw Error(echoed(target) + ": the passes are written as one multi-layer OpenEXR file; name it .exr");
        checkWritableImagePath(target);
    }
    const Scene scene = sceneWith(s, alpha, filter, aovs);
    BackgroundWork background(progress, cancel, what);
    ChannelImage passes;
    TraceStats stats;
    double validateSeconds = 0.0;
    background.run([&] {
        const auto start = std::chrono::steady_clock::now();
        validateScene(scene);
        validateSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        RenderOptions options;
        options.threads = threads;
        options.clampSamples = clampSamples;
        options.progress = background.progressSink();
        options.cancel = background.cancelFlag();
        if (kept) {
            withTraced(*kept, scene, what, stats, [&](const TraceScene& t) { passes = renderWithAovs(scene, t, options, &stats.render).passes; });
        } else {
            BuildOptions build;
            build.cancel = background.cancelFlag();
            const TraceScene traced(scene, build);
            passes = renderWithAovs(scene, traced, options, &stats.render).passes;
            stats.buildSeconds = traced.buildSeconds();
            stats.triangles = traced.triangleCount();
            stats.instances = traced.instanceCount();
        }
        // As `celray render --aov FILE.exr` writes them: one multi-layer EXR, atomically.
        if (!target.empty()) writeChannelImage(passes, target);
    });
    fillStats(statsOut, stats, validateSeconds);
    if (!headerOut.is_none()) {
        py::dict header = headerOut.cast<py::dict>();
        for (const auto& [name, value] : passes.attributes) header[py::str(name)] = value;
    }
    return passesToDict(std::move(passes));
}

py::object compareScene(const PyScene& s, const py::object& outDir, int threads, const py::object& progress, const py::object& cancel,
                        const py::object& shaders) {
    const std::string what = echoed(s.scene.source) + ": compare";
    checkThreads(threads, what);
    std::string folder;
    if (!outDir.is_none()) folder = outDir.cast<std::filesystem::path>().string();
    CompareOptions options;
    options.raster = rasterOptions(shaders);
    options.threads = threads;
    const Scene scene = s.scene;
    BackgroundWork background(progress, cancel, what);
    options.traceProgress = background.progressSink();
    options.cancel = background.cancelFlag();
    std::string json;
    background.run([&] {
        validateScene(scene);
        if (!folder.empty()) {
            std::error_code ec;
            std::filesystem::create_directories(folder, ec);
            if (ec) throw fileError(folder, "cannot create the folder (" + ec.message() + ")");
        }
        CompareResult result = compare(scene, options);
        if (!folder.empty()) writeCompareReport(folder, result);
        json = compareReportJson(result);
    });
    return py::module_::import("json").attr("loads")(json);
}

}  // namespace

void bindRender(py::module_& m) {
    m.def("render", &renderScene, py::arg("scene"), py::arg("backend") = "trace", py::arg("threads") = 0, py::arg("progress") = py::none(),
          py::arg("cancel") = py::none(), py::arg("clamp_samples") = true, py::arg("raster_shaders") = py::none(),
          py::arg("stats") = py::none(), py::kw_only(), py::arg("alpha") = py::none(), py::arg("filter") = py::none(),
          py::arg("traced") = py::none(),
          R"(Renders a scene and returns the image: a float32 NumPy array (height, width, 4), rows top-down,
linear RGBA as the framebuffer holds it (alpha: coverage; the raster back end's is 1).

backend: "trace" (Embree) or "raster" (the seed's GLSL through OpenGL, headless EGL).
threads: tracer workers, 0 one per core; the image is the same for any number.
progress: None or a callable progress(fraction), called on this thread with the GIL held (0 first,
    1 at the end). cancel: None, an object with is_set() (threading.Event) or a callable returning
    bool, checked every few milliseconds; once true the render stops and raises
    celray.Error("... render cancelled"). The GIL is released while rendering.
clamp_samples: clamp each sample to [0, 1] before averaging the samples of a pixel, as `celray
    render` does for 8-bit outputs (PNG); False keeps unclamped averages, as it does for EXR. Only
    scenes with samples > 1 differ.
raster_shaders: for the raster back end, a folder with your own phong.vert and phong.frag.
stats: None or a dict, filled (traced renders) with validate_seconds, build_seconds (the BVH),
    render_seconds, line_seconds, primary_rays, shadow_rays, line_rays, triangles and instances.
alpha, filter: None renders with the scene's alpha and filter (scene.alpha, scene.filter); given,
    they replace them for this render, as --alpha and --filter do (the filter as scene.filter
    takes it: "gaussian", "gaussian:2", ("box", 2)). With alpha the background is transparent and
    the colour premultiplied; write it with write_image(image, path, alpha=True).
traced: None builds the BVH for this render; a celray.TraceScene of the scene renders with its
    kept BVH (the same image bit for bit; build_seconds 0). Objects moved since it was built or
    updated raise celray.Error: call traced.update(scene) first.
Raises celray.Error with celray's one-line message for an invalid scene (celray.SettingError, a
ValueError too, for a bad alpha or filter).)");
    m.def("render_passes", &renderPasses, py::arg("scene"), py::arg("threads") = 0, py::arg("progress") = py::none(),
          py::arg("cancel") = py::none(), py::arg("clamp_samples") = true, py::kw_only(), py::arg("alpha") = py::none(),
          py::arg("filter") = py::none(), py::arg("aovs") = py::none(), py::arg("path") = py::none(), py::arg("header") = py::none(),
          py::arg("stats") = py::none(), py::arg("traced") = py::none(),
          R"(Traces the scene once and returns its render passes (AOVs) as a dict: channel name -> float32
NumPy array of shape (height, width), rows top-down, in the order the render makes them (the
channels of the multi-layer EXR `celray render --aov` writes; tracer/cli/README.md, "Render passes"):

    R G B A        the colour image as render returns it (A: coverage)
    Z              view depth (+inf on the background)   N.X N.Y N.Z  view-space normal
    intensity      toon intensity after the shadow test   band  0 low, 1 mid, 2 highlight
    line, line.<kind>   feature-line strength           shadow  1 where a shadow ray was blocked
    objectId, materialId   indices (-1 on the background)
    CryptoObject00.R ... CryptoMaterial00.A (01, 02 where pixels rank more names)   Cryptomatte ranks

aovs: the passes to make, by name (as scene.aovs; None: the scene's, whose default is all).
alpha, filter, threads, progress, cancel, clamp_samples, stats and traced as for render. path: also write
the passes there as one multi-layer .exr, the very file `celray render --aov` writes (A, N,
intensity, band, line and shadow stored as half; the arrays hold the float values). header:
None or a dict, filled with the EXR's string attributes (the Cryptomatte names, hashes and
manifests).)");
    m.def("compare", &compareScene, py::arg("scene"), py::arg("out_dir") = py::none(), py::arg("threads") = 0,
          py::arg("progress") = py::none(), py::arg("cancel") = py::none(), py::arg("raster_shaders") = py::none(),
          R"(Renders the scene with both back ends and explains every pixel where they differ, as `celray compare`.

Returns report.json as a dict (metrics, pixel classes, band confusion, line widths, ...); with
out_dir it also writes raster.png, trace.png, diff.png, side_by_side.png, report.json and
report.html there (created if missing). progress and cancel as for render (progress follows the
trace).)");
}

}  // namespace celray::python
