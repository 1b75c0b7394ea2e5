#pragma once
// Python values as a scene file's keys. The module writes what it is given (keyword arguments,
// dicts, celray.Band and the other blocks) as the JSON of one scene-file block and has the
// library's own block reader read it (<celray/scene_file.hpp>), so a setting made in Python is
// checked as the same key in a file is, and a bad one is refused with the file's one-line message.
#include <initializer_list>
#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include <celray/error.hpp>

namespace celray::python {

namespace py = pybind11;

// A value the scene file's reader refuses: celray.SettingError in Python, both a celray.Error and
// a ValueError.
class SettingError : public Error {
public:
    using Error::Error;
};

// Keys of one scene-file block given by keyword, kept as given (file key -> Python value) until a
// block reader reads them: the base of celray.Band, Highlight and Rim, and of the list entries.
struct KeyBlock {
    py::dict keys;
};

// The JSON text of a block: dicts (str keys), lists, tuples and arrays, str and paths, bool, int,
// float and NumPy scalars, None (null), and KeyBlocks (their keys). A number that is not finite
// raises SettingError with the file's words for a number past float range ("<source>:
// <where>.<key>: must be finite and within float range", "elements must be ..." in an array), any
// other type TypeError naming the key.
std::string sceneJson(const py::handle& value, const std::string& source, const std::string& where);

// A new dict with the same items (py::dict(d) would be the same dict).
py::dict copied(const py::dict& keys);

// A dict of the given file keys whose values are not None, in order.
py::dict givenKeys(std::initializer_list<std::pair<const char*, py::object>> keys);

// Runs read() (a library block reader); the celray::Error it throws becomes a SettingError.
template <class Read>
auto readSetting(Read&& read) -> decltype(read()) {
    try {
        return read();
    } catch (const SettingError&) {
        throw;
    } catch (const Error& e) {
        throw SettingError(e.what());
    }
}

}  // namespace celray::python
