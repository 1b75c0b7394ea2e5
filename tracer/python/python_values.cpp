#include "tracer/python/python_values.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <celray/error.hpp>

namespace celray::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IndexArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

py::object& warningCategory() {
    // Leaked on purpose: a py::object destroyed after the interpreter has finalised would crash.
    static py::object* category = new py::object();
    return *category;
}

bool isNumberKind(char kind) { return kind == 'f' || kind == 'i' || kind == 'u'; }
bool isIntegerKind(char kind) { return kind == 'i' || kind == 'u'; }

std::string dtypeText(const py::array& array) { return py::str(array.dtype()).cast<std::string>(); }

// The array behind `value` when it has `columns` columns (0: a flat (M,) array) of a kind `accept`
// takes; the message says which shape was expected and which came.
py::array checkedArray(const py::handle& value, int columns, bool integers, const std::string& what) {
    py::array array;
    try {
        array = asArray(value);
    } catch (const py::error_already_set&) {
        throw Error(what + ": expected an array of numbers, got a " + std::string(py::str(py::type::of(value).attr("__name__"))));
    }
    const std::string expected = columns == 0 ? "(M,)" : (columns == 3 && integers ? "(M, 3)" : "(N, " + std::to_string(columns) + ")");
    const char kind = array.dtype().kind();
    if (integers ? !isIntegerKind(kind) : !isNumberKind(kind))
        throw Error(what + ": expected an " + expected + " array of " + (integers ? "integers" : "numbers") + ", got dtype " +
                    dtypeText(array));
    const bool shapeOk = columns == 0 ? array.ndim() == 1 : array.ndim() == 2 && array.shape(1) == columns;
    if (!shapeOk) throw Error(what + ": expected an " + expected + " array, got shape " + shapeText(array));
    return array;
}

template <typename Vec>
std::vector<Vec> floatRows(const py::handle& value, int columns, const std::string& what) {
    const FloatArray floats = FloatArray::ensure(checkedArray(value, columns, false, what));
    if (!floats) throw py::error_already_set();
    std::vector<Vec> rows(std::size_t(floats.shape(0)));
    static_assert(sizeof(Vec) == sizeof(float) * Vec::length(), "glm vectors are packed floats");
    if (!rows.empty()) std::memcpy(rows.data(), floats.data(), rows.size() * sizeof(Vec));
    return rows;
}

IndexArray indexArray(const py::handle& value, int columns, const std::string& what) {
    const py::array array = checkedArray(value, columns, true, what);
    // uint64 values above int64's range would wrap to negative in the cast below.
    if (array.dtype().kind() == 'u' && array.dtype().itemsize() == 8) {
        const auto max = py::module_::import("numpy").attr("max");
        if (array.size() > 0 && max(array).cast<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
            throw Error(what + ": an index is past 2^32 - 1");
    }
    IndexArray indices = IndexArray::ensure(array);
    if (!indices) throw py::error_already_set();
    const std::int64_t* data = indices.data();
    for (py::ssize_t i = 0; i < indices.size(); ++i) {
        if (data[i] < 0) throw Error(what + ": value " + std::to_string(data[i]) + " at " + std::to_string(columns ? i / columns : i) + " is negative");
        if (data[i] > std::int64_t(std::numeric_limits<std::uint32_t>::max()))
            throw Error(what + ": value " + std::to_string(data[i]) + " is past 2^32 - 1");
    }
    return indices;
}

}  // namespace

py::array asArray(const py::handle& value) {
    static py::object* asarray = new py::object(py::module_::import("numpy").attr("asarray"));
    return py::array((*asarray)(value));
}

std::string shapeText(const py::array& array) {
    std::string text = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) text += (i ? ", " : "") + std::to_string(array.shape(i));
    return text + (array.ndim() == 1 ? ",)" : ")");
}

glm::vec3 toVec3(const py::handle& value, const std::string& what) {
    py::array array;
    try {
        array = asArray(value);
    } catch (const py::error_already_set&) {
        throw Error(what + ": expected 3 numbers");
    }
    if (!isNumberKind(array.dtype().kind()) || array.ndim() != 1 || array.shape(0) != 3)
        throw Error(what + ": expected 3 numbers, got " + std::string(py::repr(value)).substr(0, 80));
    const FloatArray floats = FloatArray::ensure(array);
    const glm::vec3 v(floats.at(0), floats.at(1), floats.at(2));
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(v[c])) throw Error(what + ": values must be finite, got " + std::string(py::repr(value)).substr(0, 80));
    return v;
}

py::tuple fromVec3(const glm::vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

glm::mat4 toMat4(const py::handle& value, const std::string& what) {
    py::array array;
    try {
        array = asArray(value);
    } catch (const py::error_already_set&) {
        throw Error(what + ": expected a (4, 4) array");
    }
    if (!isNumberKind(array.dtype().kind())) throw Error(what + ": expected a (4, 4) array of numbers, got dtype " + dtypeText(array));
    if (array.ndim() != 2 || array.shape(0) != 4 || array.shape(1) != 4)
        throw Error(what + ": expected a (4, 4) array, got shape " + shapeText(array));
    const FloatArray floats = FloatArray::ensure(array);
    glm::mat4 m;
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) {
            const float x = floats.at(row, col);
            if (!std::isfinite(x)) throw Error(what + ": values must be finite (row " + std::to_string(row) + ", column " + std::to_string(col) + ")");
            m[col][row] = x;
        }
    return m;
}

py::array_t<float> fromMat4(const glm::mat4& m) {
    py::array_t<float> array({4, 4});
    auto out = array.mutable_unchecked<2>();
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col) out(row, col) = m[col][row];
    return array;
}

std::vector<glm::vec3> vec3Rows(const py::handle& value, const std::string& what) { return floatRows<glm::vec3>(value, 3, what); }
std::vector<glm::vec2> vec2Rows(const py::handle& value, const std::string& what) { return floatRows<glm::vec2>(value, 2, what); }

std::vector<glm::uvec3> triangleRows(const py::handle& value, const std::string& what) {
    const IndexArray indices = indexArray(value, 3, what);
    std::vector<glm::uvec3> triangles(std::size_t(indices.shape(0)));
    const std::int64_t* data = indices.data();
    for (std::size_t i = 0; i < triangles.size(); ++i)
        triangles[i] = glm::uvec3(std::uint32_t(data[3 * i]), std::uint32_t(data[3 * i + 1]), std::uint32_t(data[3 * i + 2]));
    return triangles;
}

std::vector<std::uint32_t> slotValues(const py::handle& value, const std::string& what) {
    const IndexArray indices = indexArray(value, 0, what);
    return std::vector<std::uint32_t>(indices.data(), indices.data() + indices.size());
}

void setWarningCategory(const py::object& category) { warningCategory() = category; }

void warnLines(const std::vector<std::string>& lines) {
    for (const std::string& line : lines)
        if (PyErr_WarnEx(warningCategory().ptr(), line.c_str(), 1) != 0) throw py::error_already_set();
}

std::string describeValue(const py::handle& value) {
    const std::string type = Py_TYPE(value.ptr())->tp_name;
    std::string text = py::repr(value).cast<std::string>();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return type + " " + echoed(text);
}

}  // namespace celray::python
