#pragma once
// The scene's output settings (the scene file's image keys alpha, colorSpace, filter and aovs):
// Scene properties, and the overrides render and render_passes take. Python values are written as
// the image block's JSON and read by the library's image reader (readImageOutputBlock).
#include <string>

#include <pybind11/pybind11.h>

#include <celray/scene.hpp>
#include "tracer/python/scene_binding.hpp"

namespace celray::python {

namespace py = pybind11;

// Reads the image keys given (file names; None values skipped) over `image`; a bad one raises
// SettingError("<source>: image.<key>: ...").
void readImageKeys(ImageSettings& image, const std::string& source, const py::dict& keys);

// A filter as the image block's "filter" object: "TYPE" or "TYPE:WIDTH" (the --filter option's
// form), (TYPE, WIDTH), a dict {"type", "width"}, or None (the box of width 1).
py::object filterBlock(const py::object& value);

// Scene.alpha, color_space, filter and aovs.
void bindImageOutput(SceneClass& scene);

}  // namespace celray::python
