#pragma once
// celray.Light (light_binding.cpp) and what the scene's light and lights properties need of it.
#include <string>

#include <pybind11/pybind11.h>

#include <celray/lights.hpp>
#include <celray/material.hpp>
#include <celray/scene.hpp>

namespace celray::python {

namespace py = pybind11;

struct PyLight {
    Light seed;        // the seed's light (made without type)
    py::dict entry;    // a list entry (made with type): its keys as given, the scene file's names
    LightEntry read;   // that entry as the file's reader read it
};

// The key light a celray.Light makes: the seed's light as it is, a list entry by the list's key
// rules (a point or directional light of intensity 1; the message starts with `source`).
Light keyLightOf(const PyLight& light, const std::string& source);
// The scene's lights as list entries, the key light first.
py::list lightsOf(const Scene& scene);
// Reads a list of celray.Light (or dicts of the file's keys) as the file's "lights"; None drops
// the fill lights and keeps the key light.
void setLights(Scene& scene, const py::object& value);

}  // namespace celray::python
