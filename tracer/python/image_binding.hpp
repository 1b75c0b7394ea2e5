#pragma once
// Images between celray and NumPy.
#include <pybind11/numpy.h>

#include <celray/channel_image.hpp>
#include <celray/image.hpp>

namespace celray::python {

namespace py = pybind11;

// The image as a float32 (height, width, 4) array, rows top-down, without a copy: the array owns
// the image's pixels.
py::array imageToArray(Image image);

// Named channels (render passes) as a dict: channel name -> float32 (height, width) array, rows
// top-down, in the image's channel order, without a copy: the arrays share the planes.
py::dict passesToDict(ChannelImage passes);

}  // namespace celray::python
