#pragma once
// celray.TraceScene: a BVH kept between renders (celray::TraceScene), updated when objects move.
#include <memory>
#include <shared_mutex>
#include <vector>

#include <pybind11/pybind11.h>

#include <celray/mesh.hpp>
#include <celray/trace.hpp>

namespace celray::python {

namespace py = pybind11;

struct PyTraceScene {
    std::unique_ptr<TraceScene> traced;
    // The meshes it reads (Embree shares their triangle arrays): kept alive while it traces them,
    // whatever happens to the Python scene.
    std::vector<std::shared_ptr<const TriangleMesh>> meshes;
    // Renders (GIL released, maybe on several Python threads) share it; update() takes it alone.
    std::shared_mutex lock;
};

// The TraceScene passed as render's or render_passes' `traced` (TypeError for anything else) and
// held for the render; `what` starts the messages.
PyTraceScene& tracedArgument(const py::object& traced, const std::string& what);

void bindTraceScene(py::module_& m);

}  // namespace celray::python
