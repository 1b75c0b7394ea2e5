// render_svg: the visible lines as vector strokes (celray/strokes.hpp), as `celray render --svg` writes
// them. The scene is copied with the GIL held, the strokes made with it released (BackgroundWork).
#include <chrono>
#include <filesystem>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include <celray/strokes.hpp>
#include <celray/trace.hpp>
#include "tracer/python/background_work.hpp"
#include "tracer/python/bindings.hpp"
#include "tracer/python/scene_binding.hpp"

namespace celray::python {

namespace {

py::str renderSvg(const PyScene& s, const py::object& path, int threads, const py::object& progress, const py::object& cancel,
                  const py::object& statsOut) {
    const std::string what = echoed(s.scene.source) + ": render_svg";
    if (threads < 0 || threads > 4096) throw py::value_error(what + ": threads must be in 0..4096 (0: one per core), got " + std::to_string(threads));
    if (!statsOut.is_none() && !py::isinstance<py::dict>(statsOut)) throw py::type_error(what + ": stats: expected None or a dict to fill");
    const std::string target = path.is_none() ? std::string() : path.cast<std::filesystem::path>().string();
    const Scene scene = s.scene;
    BackgroundWork background(progress, cancel, what);
    std::string document;
    StrokeStats stats;
    std::size_t strokeCount = 0;
    background.run([&] {
        validateScene(scene);
        BuildOptions build;
        build.cancel = background.cancelFlag();
        const TraceScene traced(scene, build);
        RenderOptions options;
        options.threads = threads;
        options.cancel = background.cancelFlag();
        const std::vector<Stroke> strokes = visibleStrokes(scene, traced, options, &stats);
        strokeCount = strokes.size();
        document = svgDocument(scene, strokes);
        if (!target.empty()) writeSvg(scene, strokes, target);
    });
    if (!statsOut.is_none()) {
        py::dict out = statsOut.cast<py::dict>();
        out["edges"] = stats.edges;
        out["chains"] = stats.chains;
        out["rays"] = stats.rays;
        out["strokes"] = strokeCount;
        out["stroke_seconds"] = stats.seconds;
    }
    return py::str(document);
}

}  // namespace

void bindSvg(py::module_& m) {
    m.def("render_svg", &renderSvg, py::arg("scene"), py::arg("path") = py::none(), py::arg("threads") = 0,
          py::arg("progress") = py::none(), py::arg("cancel") = py::none(), py::arg("stats") = py::none(),
          R"(The scene's visible feature lines as vector strokes: the SVG document, as a str, that
`celray render --svg FILE` writes (the image size as its viewBox; one group per kind: contour,
crease, border, material; each stroke with its object's line width and colour).

path: also write it there (atomically). threads, progress and cancel as for render (the document is
the same for any thread count). stats: None or a dict, filled with edges, chains, rays (occlusion
rays), strokes and stroke_seconds.
Raises celray.Error with celray's one-line message for an invalid scene or a file it cannot write.)");
}

}  // namespace celray::python
