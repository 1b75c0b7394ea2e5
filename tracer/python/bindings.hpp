#pragma once
// The parts of the `celray` Python module, each adding its classes and functions to the module in
// PYBIND11_MODULE (module.cpp), in this order: settings before the scene that holds them, the
// scene before the functions that take it.
#include <pybind11/pybind11.h>

namespace celray::python {

namespace py = pybind11;

void bindSettings(py::module_& m);  // Camera, Light, LineStyle, Material, Texture, Toon, Band, Highlight, Rim
void bindScene(py::module_& m);     // Scene, SceneObject, load_scene
void bindRender(py::module_& m);    // render, render_passes, compare
void bindImages(py::module_& m);    // write_image, read_image, read_passes
void bindSvg(py::module_& m);       // render_svg

}  // namespace celray::python
