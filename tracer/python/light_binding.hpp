#pragma once
// celray.Light (light_binding.cpp) and what the scene's light and lights properties need of it.
#include <string>

#include <pybind11/pybind11.h>

#include <celray/lights.hpp>
#include <celray/scene.hpp>

namespace celray::python {

namespace py = pybind11;

// One class for both forms: the light itself, and, for a list entry (made with type), the keys
// it was given (the scene file's names: what "key" and an unset ambient_strength read from).
struct PyLight {
    Light light;       // the seed's light (made without type) or the entry as the file's reader read it
    py::dict entry;    // a list entry's keys as given; empty: the seed's form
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
