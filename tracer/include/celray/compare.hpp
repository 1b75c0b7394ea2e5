#pragma once
// celray's comparison mode as a library: render a scene with the raster version (the seed's GLSL
// through OpenGL) and with the tracer, and explain every pixel where they differ.
//
//     celray::CompareResult result = celray::compare(scene);
//     celray::writeCompareReport("out/compare", result);   // PNGs, report.json, report.html
//     return result.passed() ? 0 : 1;                                 // passed: no unexplained pixel
//
// Both sides render one sample per pixel (the tracer's sample sits exactly where OpenGL samples),
// whatever the scene's image.samples says; the report notes it when the scene asks for more.
// Colour is compared opaque: a scene with image.alpha is compared as if alpha were off (both sides
// composited over image.background), which the report's notes say.
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/image.hpp>
#include <celray/raster.hpp>
#include <celray/scene.hpp>

namespace celray {

struct CompareOptions {
    RasterOptions raster;          // GL platform and shader folder; the probe pass is always on
    int threads = 0;               // tracer threads, 0: all cores
    float bandEpsilon = kDefaultBandEpsilon;
    float silhouetteEpsilon = kDefaultSilhouetteEpsilon;
    float depthTolerance = kDefaultDepthTolerance;  // window-space depth, for the depth-precision class
    int tolerance = 1;             // 8-bit levels within which a difference is "rounding"
    std::function<void(const std::string&)> log;   // one line per finished stage (for --verbose)
    std::function<void(double)> traceProgress;     // as RenderOptions::progress
    const std::atomic<bool>* cancel = nullptr;     // stops the trace (throws Error)
};

// What was compared and how, for the report.
struct CompareRun {
    std::string rasterSource, traceSource;
    int width = 0, height = 0;
    std::size_t triangles = 0;
    bool shadows = false;
    std::string device;        // GL_RENDERER, GL_VERSION, EGL platform
    std::string colorProgram;  // the raster's shaders
    std::string probeProgram;
    AnalysisSettings settings;
    std::vector<std::string> notes;
    std::vector<std::pair<std::string, double>> timings;  // stage, seconds
};

struct CompareResult {
    Image8 raster, trace, diff, sideBySide;
    PixelAnalysis analysis;
    // The traced image's line widths: the seed's N.V line (from the per-pixel records) and each
    // feature line kind (from the line planes), in the order of LineWidthReport.
    LineWidthReport lineWidths;
    CompareRun run;
    std::size_t unexplained = 0;  // pixels no class explains (analysis.metrics.unexplained())
    bool passed() const { return unexplained == 0; }
};

// Rasterises rasterScene and traces traceScene (normally the same scene; two differing ones compare
// two configurations). They must have the same image size. Throws Error on EGL/GL, shader, Embree
// or size problems.
CompareResult compareScenes(const Scene& rasterScene, const Scene& traceScene, const CompareOptions& options = {});

// The usual case: one scene, both back ends.
inline CompareResult compare(const Scene& scene, const CompareOptions& options = {}) {
    return compareScenes(scene, scene, options);
}

// Writes raster.png, trace.png, diff.png, side_by_side.png, report.json and report.html (images
// inlined as data: URIs) into an existing folder, each atomically. Adds a "write" timing.
void writeCompareReport(const std::string& folder, CompareResult& result);

// report.json's text for a result, without writing anything (a host that wants the numbers, such
// as the Python module's compare(), parses it).
std::string compareReportJson(const CompareResult& result);

}  // namespace celray
