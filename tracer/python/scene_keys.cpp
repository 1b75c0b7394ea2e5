#include "tracer/python/scene_keys.hpp"

#include <cmath>

namespace celray::python {

namespace {

struct NumPyScalars {
    py::object boolean, integer, floating, array;
};

const NumPyScalars& numpyScalars() {
    // Leaked on purpose: py::objects destroyed after the interpreter has finalised would crash.
    static const NumPyScalars* types = [] {
        const py::module_ np = py::module_::import("numpy");
        return new NumPyScalars{np.attr("bool_"), np.attr("integer"), np.attr("floating"), np.attr("ndarray")};
    }();
    return *types;
}

std::string joined(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

bool isNumber(const py::handle& value, const NumPyScalars& np) { return PyFloat_Check(value.ptr()) || py::isinstance(value, np.floating); }

// A float as the reader takes it; `what` is its message when it is not finite, the file's words
// for a number past float range (a key's "must be ...", an array's "elements must be ...").
py::object finiteNumber(const py::handle& value, const std::string& path, const std::string& source, const char* what) {
    const double number = value.cast<double>();
    if (!std::isfinite(number)) throw SettingError(echoed(source) + ": " + echoed(path) + ": " + what);
    return py::float_(number);
}

// `value` as plain Python values json.dumps writes the way the scene file's reader reads them.
py::object plain(const py::handle& value, const std::string& path, const std::string& source) {
    const NumPyScalars& np = numpyScalars();
    if (value.is_none()) return py::none();
    if (PyBool_Check(value.ptr()) || py::isinstance(value, np.boolean)) return py::bool_(value.cast<bool>());
    if (PyLong_Check(value.ptr()) || py::isinstance(value, np.integer)) return py::int_(py::reinterpret_borrow<py::object>(value));
    if (isNumber(value, np)) return finiteNumber(value, path, source, "must be finite and within float range");
    if (py::isinstance<py::str>(value)) return py::reinterpret_borrow<py::object>(value);
    if (py::hasattr(value, "__fspath__")) return py::module_::import("os").attr("fspath")(value);
    if (py::isinstance<KeyBlock>(value)) return plain(value.cast<const KeyBlock&>().keys, path, source);
    if (py::isinstance<py::dict>(value)) {
        py::dict out;
        for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
            if (!py::isinstance<py::str>(item.first))
                throw py::type_error(echoed(source) + ": " + echoed(path) + ": keys must be strings, got " +
                                     py::repr(item.first).cast<std::string>().substr(0, 80));
            const std::string key = item.first.cast<std::string>();
            out[item.first] = plain(item.second, joined(path, key), source);
        }
        return std::move(out);
    }
    if (py::isinstance(value, np.array)) return plain(value.attr("tolist")(), path, source);
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        py::list out;
        std::size_t index = 0;
        for (const py::handle item : value) {
            const std::string at = path + "[" + std::to_string(index++) + "]";
            out.append(isNumber(item, np) ? finiteNumber(item, path, source, "elements must be finite and within float range")
                                          : plain(item, at, source));
        }
        return std::move(out);
    }
    throw py::type_error(echoed(source) + ": " + echoed(path) + ": expected a number, string, boolean, list or dict (a scene file's value), got " +
                         py::type::of(value).attr("__name__").cast<std::string>());
}

}  // namespace

std::string sceneJson(const py::handle& value, const std::string& source, const std::string& where) {
    static const py::object* dumps = new py::object(py::module_::import("json").attr("dumps"));
    return (*dumps)(plain(value, where, source), py::arg("allow_nan") = false).cast<std::string>();
}

py::dict copied(const py::dict& keys) { return py::reinterpret_steal<py::dict>(PyDict_Copy(keys.ptr())); }

py::dict givenKeys(std::initializer_list<std::pair<const char*, py::object>> keys) {
    py::dict out;
    for (const auto& [key, value] : keys)
        if (!value.is_none()) out[key] = value;
    return out;
}

}  // namespace celray::python
