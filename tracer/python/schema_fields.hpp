#pragma once
// A field table's keys as Python has them (celray/parameter_table.hpp): the keyword of a file key
// is its snake_case, its value a float, int, bool, colour tuple or choice name, its docstring the
// table's words and range. The classes built from a table (celray.Toon and its blocks,
// celray.LineStyle) read these, so a key declared there is a keyword here without a line of its own.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include <pybind11/pybind11.h>

#include <celray/parameter_table.hpp>
#include "tracer/python/python_values.hpp"

namespace celray::python {

// The Python name of a key: its snake_case (shadowTint -> shadow_tint).
inline std::string snakeCase(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (std::isupper(static_cast<unsigned char>(c))) {
            out += '_';
            out += char(std::tolower(static_cast<unsigned char>(c)));
        } else {
            out += c;
        }
    }
    return out;
}

// A member as Python has it: float, int, bool, a colour tuple, an enum's name; None for a custom field.
template <class T>
py::object fieldValue(const Field<T>& f, const T& object) {
    if (f.number) return py::float_(object.*f.number);
    if (f.integer) return py::int_(object.*f.integer);
    if (f.flag) return py::bool_(object.*f.flag);
    if (f.vector) return fromVec3(object.*f.vector);
    if (f.getChoice) return py::str(f.choices[f.getChoice(object)]);
    return py::none();
}

// A default as the docstring shows it: 0.3, not the float's 0.30000001192092896.
template <class T>
std::string defaultText(const Field<T>& f, const T& object) {
    const auto number = [](float v) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", double(v));
        return std::string(text);
    };
    if (f.number) return number(object.*f.number);
    if (f.vector) {
        const glm::vec3& v = object.*f.vector;
        return "(" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ")";
    }
    return std::string(py::str(py::repr(fieldValue(f, object))));
}

// " In [lo, hi]." / " At least lo." / "": a field's range as its docstring gives it.
inline std::string rangeDoc(const FieldRange& r) {
    const auto text = [](double v) {
        std::string t = std::to_string(v);
        while (t.size() > 1 && t.back() == '0') t.pop_back();
        if (t.back() == '.') t.pop_back();
        return t;
    };
    const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
    if (lo && hi) return std::string(" In ") + (r.minOpen ? "(" : "[") + text(r.min) + ", " + text(r.max) + (r.maxOpen ? ")." : "].");
    if (lo) return (r.minOpen ? " Above " : " At least ") + text(r.min) + ".";
    return "";
}

// A field's docstring: its words, capitalised, then its range.
template <class T>
std::string fieldDoc(const Field<T>& f) {
    std::string doc = std::string(f.doc) + "." + rangeDoc(f.range);
    doc[0] = char(std::toupper(static_cast<unsigned char>(doc[0])));
    return doc;
}

}  // namespace celray::python
