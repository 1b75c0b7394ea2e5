// celray.TraceScene from Python: build once, render many frames, update() when objects move.
#include "tracer/python/trace_scene_binding.hpp"

#include <mutex>
#include <string>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tracer/python/background_work.hpp"
#include "tracer/python/bindings.hpp"
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_binding.hpp"

namespace celray::python {

namespace {

Instancing instancingNamed(const std::string& name, const std::string& what) {
    if (name == "auto") return Instancing::Auto;
    if (name == "always") return Instancing::Always;
    if (name == "never") return Instancing::Never;
    throw py::value_error(what + ": instancing '" + echoed(name) + "': expected 'auto', 'always' or 'never'");
}

std::vector<std::shared_ptr<const TriangleMesh>> meshesOf(const Scene& scene) {
    std::vector<std::shared_ptr<const TriangleMesh>> meshes;
    for (const SceneObject& object : scene.objects) meshes.push_back(object.mesh);
    return meshes;
}

std::unique_ptr<PyTraceScene> build(const PyScene& s, const std::string& instancing, const py::object& progress, const py::object& cancel) {
    const std::string what = echoed(s.scene.source) + ": TraceScene";
    BuildOptions options;
    options.instancing = instancingNamed(instancing, what);
    auto out = std::make_unique<PyTraceScene>();
    const Scene scene = s.scene;  // meshes shared, not copied
    BackgroundWork background(progress, cancel, what);
    options.cancel = background.cancelFlag();
    background.run([&] {
        validateScene(scene);
        out->traced = std::make_unique<TraceScene>(scene, options);
    });
    out->meshes = meshesOf(scene);
    return out;
}

const char* updateName(TraceUpdate update) {
    switch (update) {
        case TraceUpdate::Kept: return "kept";
        case TraceUpdate::Refit: return "refit";
        case TraceUpdate::Rebuilt: return "rebuilt";
    }
    return "?";
}

std::string update(PyTraceScene& t, const PyScene& s, const py::object& progress, const py::object& cancel) {
    const std::string what = echoed(s.scene.source) + ": TraceScene.update";
    const Scene scene = s.scene;
    BackgroundWork background(progress, cancel, what);
    TraceUpdate done = TraceUpdate::Kept;
    background.run([&] {
        std::unique_lock<std::shared_mutex> alone(t.lock);  // waits for renders using it to finish
        validateScene(scene);
        done = t.traced->update(scene, background.cancelFlag());
    });
    // Only now may the old meshes go: the updated BVH no longer reads them.
    t.meshes = meshesOf(scene);
    return updateName(done);
}

}  // namespace

PyTraceScene& tracedArgument(const py::object& traced, const std::string& what) {
    if (!py::isinstance<PyTraceScene>(traced))
        throw py::type_error(what + ": traced: expected a celray.TraceScene, got " + std::string(py::str(py::type::of(traced).attr("__name__"))));
    return traced.cast<PyTraceScene&>();
}

void bindTraceScene(py::module_& m) {
    py::class_<PyTraceScene> traced(m, "TraceScene", R"(The traced back end's BVH of a scene, kept between renders.

    traced = celray.TraceScene(scene)             # builds the BVH once
    for frame in range(36):
        scene.camera = ...                        # camera, lights, look: read at each render
        scene.objects[2].matrix = M               # objects may move: then
        traced.update(scene)                      # refit (or rebuild if the meshes changed)
        image = celray.render(scene, traced=traced)

A frame rendered with a kept or updated TraceScene is bit for bit the frame a fresh render gives
with the same instancing. render refuses a scene whose objects no longer match (update first).
instancing: "auto" (the default: a mesh used by many objects gets one BVH and instances, others are
baked in world space), "always" (every object an instance: moving objects then costs only the top
level, milliseconds; baked objects that move have their vertices re-copied and the BVH rebuilt) or
"never". progress and cancel as for render.)");
    traced.def(py::init(&build), py::arg("scene"), py::arg("instancing") = "auto", py::arg("progress") = py::none(),
               py::arg("cancel") = py::none());
    traced.def("update", &update, py::arg("scene"), py::arg("progress") = py::none(), py::arg("cancel") = py::none(),
               R"(Brings the BVH to the scene's objects and returns what that took: "kept" (nothing moved),
"refit" (only matrices changed: instance transforms set or baked vertices re-copied, the top level
recommitted) or "rebuilt" (objects added, other meshes, or a mesh's numbers changed). The GIL is
released; a render using this TraceScene on another thread finishes first. A cancelled update
raises celray.Error and the next update rebuilds.)");
    traced.def("matches", [](const PyTraceScene& t, const PyScene& s) { return t.traced->matches(s.scene); }, py::arg("scene"),
               "Whether it traces the scene's objects where they are now (the same meshes and matrices).");
    traced.def_property_readonly("build_seconds", [](const PyTraceScene& t) { return t.traced->buildSeconds(); },
                                 "Seconds its last build took (update's refits are not builds).");
    traced.def_property_readonly("triangle_count", [](const PyTraceScene& t) { return t.traced->triangleCount(); },
                                 "Triangles traced, every object's, instanced or not.");
    traced.def_property_readonly("instance_count", [](const PyTraceScene& t) { return t.traced->instanceCount(); },
                                 "Objects traced as instances of a shared mesh BVH.");
    traced.def("__repr__", [](const PyTraceScene& t) {
        return "<celray.TraceScene " + std::to_string(t.meshes.size()) + " objects, " + std::to_string(t.traced->triangleCount()) +
               " triangles>";
    });
}

}  // namespace celray::python
