// celray.schema(): the library's parameter declaration (celray/parameters.hpp) as Python data, so
// the Blender add-on (and any script) builds its settings from it instead of a copy by hand.
#include <cmath>

#include <pybind11/stl.h>

#include <celray/parameters.hpp>
#include "tracer/python/python_values.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

py::object defaultOf(const Parameter& p) {
    if (const auto* number = std::get_if<double>(&p.defaultValue)) {
        if (p.type == FieldType::Int) return py::int_(long(*number));
        return py::float_(*number);
    }
    if (const auto* flag = std::get_if<bool>(&p.defaultValue)) return py::bool_(*flag);
    if (const auto* name = std::get_if<std::string>(&p.defaultValue)) return py::str(*name);
    if (const auto* vector = std::get_if<glm::vec3>(&p.defaultValue)) return fromVec3(*vector);
    return py::none();
}

py::object end(double value) { return std::isfinite(value) ? py::object(py::float_(value)) : py::object(py::none()); }

}  // namespace

void bindSchema(py::module_& m) {
    m.def(
        "schema",
        [] {
            py::list out;
            for (const Parameter& p : parameters()) {
                py::dict d;
                d["key"] = p.key;
                d["type"] = fieldTypeName(p.type);
                d["default"] = defaultOf(p);
                d["min"] = end(p.range.min);
                d["max"] = end(p.range.max);
                d["min_open"] = p.range.minOpen;
                d["max_open"] = p.range.maxOpen;
                d["unit"] = p.unit;
                d["doc"] = p.doc;
                d["choices"] = p.choices;
                d["uniform"] = p.uniform;
                d["custom"] = p.custom;
                out.append(d);
            }
            return out;
        },
        R"(Every scene-file parameter the library declares, block by block: a list of dicts with key (the
file's key path, "toon.rim.power"), type ("float", "int", "bool", "color", "vec3", "enum",
"string", "list", "block"), default, min and max (None: unbounded; min_open/max_open: the end
excluded), unit, doc (one line), choices (an enum's names), uniform (its GLSL name, or "") and
custom (True: its block reads it with others, e.g. one of color and multiplier; not set alone).
The keyword of a key in celray.Toon, Rim, Highlight and Band is its last part in snake_case.)");
}

}  // namespace celray::python
