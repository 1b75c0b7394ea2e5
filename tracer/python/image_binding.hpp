#pragma once
// Images between celray and NumPy.
#include <pybind11/numpy.h>

#include <celray/image.hpp>

namespace celray::python {

namespace py = pybind11;

// The image as a float32 (height, width, 4) array, rows top-down, without a copy: the array owns
// the image's pixels.
py::array imageToArray(Image image);

}  // namespace celray::python
