#pragma once
// What the settings classes (scene_settings.cpp) share with the scene and object bindings.
#include <string>

#include <pybind11/pybind11.h>

#include <celray/material.hpp>
#include <celray/toon_preset.hpp>

namespace celray::python {

namespace py = pybind11;

// None (no texture), a path (str or os.PathLike) or a celray.Texture.
TextureRef toTexture(const py::object& value);
// presetByName with celray.Error("<what>: ...") for an unknown name.
ToonPreset presetNamed(const std::string& name, const std::string& what);

void bindLight(py::module_& m);  // Light (light_binding.cpp)
void bindToon(py::module_& m);   // Toon, Band, Highlight, Rim, presets (toon_binding.cpp)
void bindLineStyle(py::module_& m);  // LineStyle (line_style_binding.cpp)
void bindSchema(py::module_& m); // schema() (schema_binding.cpp)

}  // namespace celray::python
