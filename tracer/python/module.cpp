// The `celray` Python module: celray's public C++ API (libcelray) for Python scripts and Blender.
#include <string>

#include <pybind11/pybind11.h>

#include <celray/error.hpp>
#include <celray/version.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_keys.hpp"
#include "tracer/python/trace_scene_binding.hpp"

namespace py = pybind11;

PYBIND11_MODULE(celray, m) {
    m.doc() = R"(celray: a toon (cel) ray tracer, the seed's GLSL toon look traced with Embree.

    import celray
    scene = celray.load_scene("scenes/default.json")   # or celray.Scene(...) built from arrays
    image = celray.render(scene)                       # numpy float32, H x W x 4, rows top-down
    celray.write_image(image, "out.png")

Build a scene in code with Scene(width, height), then scene.camera = Camera(...), scene.light =
Light(...), scene.add_object(positions, triangles, matrix=..., material=Material(...)); scene.toon =
Toon(preset="cel", rim=Rim(threshold=0.4)) and scene.lights = [Light(type="point", ...), ...] take
the scene file's toon and lights keys; render_passes(scene) returns the render passes (AOVs).
render(scene, backend="raster") draws it with the seed's GLSL through OpenGL instead, and
compare(scene) explains where the two differ; TraceScene(scene) keeps the BVH between frames
(render(scene, traced=...), traced.update(scene) once objects moved). Everything a user can get wrong raises celray.Error,
whose message is celray's one line ("<file or name>: <what is wrong>"); a setting the scene file's
reader refuses raises celray.SettingError (also a ValueError) with the file's message; warnings
are celray.Warning.
Rendering releases the GIL.)";
    m.attr("__version__") = celray::version();
    // Every image and array is NumPy's: without it, fail at import, not at the first render.
    try {
        py::module_::import("numpy");
    } catch (py::error_already_set& e) {
        throw py::import_error(std::string("celray needs NumPy (Debian: python3-numpy) for this Python: ") + e.what());
    }

    // Leaked on purpose: a static py::object would be released after the interpreter has finalised.
    static auto* error = new py::exception<celray::Error>(m, "Error", PyExc_Exception);
    error->doc() = "What a user got wrong (a file, a value, a cancelled render): str(e) is celray's one-line message.";
    // A value the scene file's reader refuses is a ValueError too, as Python code expects of a bad value.
    static auto* settingError = new py::object(py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
        "celray.SettingError", "A setting the scene file's reader refuses (a celray.Error and a ValueError): str(e) is the file's one-line message.",
        py::make_tuple(*error, py::handle(PyExc_ValueError)).ptr(), nullptr)));
    m.attr("SettingError") = *settingError;
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const celray::python::SettingError& e) {
            PyErr_SetString(settingError->ptr(), e.what());
        } catch (const celray::Error& e) {
            (*error)(e.what());
        }
    });
    const py::object warning = py::reinterpret_steal<py::object>(
        PyErr_NewExceptionWithDoc("celray.Warning", "A mesh or scene problem celray repaired or ignored (one line each).", PyExc_UserWarning, nullptr));
    m.attr("Warning") = warning;
    celray::python::setWarningCategory(warning);

    celray::python::bindSettings(m);
    celray::python::bindScene(m);
    celray::python::bindTraceScene(m);
    celray::python::bindRender(m);
    celray::python::bindImages(m);
    celray::python::bindSvg(m);
}
