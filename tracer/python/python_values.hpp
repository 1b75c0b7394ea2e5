#pragma once
// Python values to celray's and back. Vectors come from any sequence of numbers, matrices and
// per-vertex data from NumPy arrays (or anything numpy.asarray takes), checked for shape, kind of
// number and finiteness before any C++ sees them. Every complaint is a celray::Error whose one-line
// message starts with what it is about ("objects[2]: positions: ..."), as a file's would.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace celray::python {

namespace py = pybind11;

// `value` as numpy.asarray makes it (no copy for an array already).
py::array asArray(const py::handle& value);
// "(4, 2)": an array's shape as NumPy prints it.
std::string shapeText(const py::array& array);

// Three finite numbers (a tuple, list or array of shape (3,)).
glm::vec3 toVec3(const py::handle& value, const std::string& what);
py::tuple fromVec3(const glm::vec3& v);

// A finite (4, 4) array in the column-vector convention NumPy users and Blender write
// (world = M @ [x, y, z, 1]); glm stores columns, so M[row][col] becomes m[col][row].
glm::mat4 toMat4(const py::handle& value, const std::string& what);
py::array_t<float> fromMat4(const glm::mat4& m);

// (N, 3) or (N, 2) numbers of any float or integer dtype, as floats (a float64 rounds as a cast
// to float does). Non-finite values are left to meshFromArrays, which names the vertex.
std::vector<glm::vec3> vec3Rows(const py::handle& value, const std::string& what);
std::vector<glm::vec2> vec2Rows(const py::handle& value, const std::string& what);
// (M, 3) triangle indices and (M,) material slots: integer dtypes, no negative value and none
// past 2^32 - 1 (the range is meshFromArrays' to check).
std::vector<glm::uvec3> triangleRows(const py::handle& value, const std::string& what);
std::vector<std::uint32_t> slotValues(const py::handle& value, const std::string& what);

// "str 'yes'": a value's type and (cut) repr, for a message about a value of the wrong kind.
std::string describeValue(const py::handle& value);

// A property assignment's value as T, or a TypeError naming the property and what it takes,
// "Scene.lines: expected a celray.LineStyle, True, False or None, got str 'yes'" (pybind's own
// "Unable to cast ..." or "incompatible function arguments" names neither).
template <typename T>
T assignedValue(const py::handle& value, const char* property, const char* expected) {
    try {
        return value.cast<T>();
    } catch (const py::cast_error&) {
        throw py::type_error(std::string(property) + ": expected " + expected + ", got " + describeValue(value));
    }
}

// Issues a Python warning (category celray.Warning) for each line; a warnings filter that turns
// them into errors raises here.
void warnLines(const std::vector<std::string>& lines);
void setWarningCategory(const py::object& category);

}  // namespace celray::python
