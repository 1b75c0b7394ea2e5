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
// presetByName and parseLightingMode with celray.Error("<what>: ...") for an unknown name.
ToonPreset presetNamed(const std::string& name, const std::string& what);
LightingMode lightingNamed(const std::string& name, const std::string& what);

}  // namespace celray::python
