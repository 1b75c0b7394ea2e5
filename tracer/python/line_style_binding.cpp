// celray.LineStyle, the scene file's "lines" block, built from its field table (kLineFields in
// <celray/lines.hpp>): every key is a keyword and a property named in snake_case, with the
// table's words as its docstring. What is given is written as the block's JSON and read by the
// library's own reader (readLinesBlock), so a style made in Python means what the same block
// means in a file, and a bad value is refused with the file's one-line message.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <celray/lines.hpp>
#include <celray/scene_file.hpp>
#include "tracer/python/bindings.hpp"
#include "tracer/python/scene_keys.hpp"
#include "tracer/python/schema_fields.hpp"
#include "tracer/python/scene_settings.hpp"

namespace celray::python {

namespace {

// The constructor's positional order, kept from before the table drove it (a caller's
// LineStyle(2.0, (1, 0, 0)) still means width and colour); every key is a keyword as well.
constexpr const char* kPositional[] = {"width", "color", "kinds", "creaseAngle", "depthThreshold", "quality", "priority", "enabled"};

const Field<LineStyle>* fieldNamed(const std::string& pythonName) {
    for (const Field<LineStyle>& f : kLineFields)
        if (f.role != FieldRole::Derived && snakeCase(f.key) == pythonName) return &f;
    return nullptr;
}

std::string keywordNames() {
    std::string names;
    for (const Field<LineStyle>& f : kLineFields)
        if (f.role != FieldRole::Derived) names += (names.empty() ? "" : ", ") + snakeCase(f.key);
    return names;
}

py::list kindNames(std::uint8_t kinds) {
    py::list names;
    for (std::uint8_t bit = 1; bit <= kLineContour; bit = std::uint8_t(bit << 1))
        if (kinds & bit) names.append(lineKindName(LineKind(bit)));
    return names;
}

py::object valueOf(const Field<LineStyle>& f, const LineStyle& s) {
    if (std::string(f.key) == "kinds") return kindNames(s.kinds);  // the table's one custom field
    return fieldValue(f, s);
}

// The given file keys read over `style` as a "lines" block.
void readKeys(LineStyle& style, const py::dict& keys) {
    const std::string text = sceneJson(keys, "LineStyle", "lines");
    readSetting([&] { readLinesBlock(text, style, "LineStyle", "lines"); });
}

std::string classDoc() {
    std::string doc = "A feature-line style (the scene file's \"lines\" block): lines of a constant width in pixels.\n\n"
                      "LineStyle(width=2.0, color=(0, 0, 0), kinds=[...], ...): every key of the block as a keyword "
                      "(snake_case), its file default where not given; enabled=True unless given.\n"
                      "Set scene.lines to one (None draws no lines), or pass one as add_object(lines=...) or Material(lines=...).\n\nKeys:";
    const LineStyle defaults;
    for (const Field<LineStyle>& f : kLineFields) {
        if (f.role == FieldRole::Derived) continue;
        const std::string shown = std::string(f.key) == "kinds" ? std::string(py::str(py::repr(kindNames(defaults.kinds))))
                                  : std::string(f.key) == "enabled" ? std::string("True")
                                                                   : defaultText(f, defaults);
        doc += "\n  " + snakeCase(f.key) + " = " + shown + ": " + fieldDoc(f);
    }
    return doc;
}

}  // namespace

void bindLineStyle(py::module_& m) {
    const std::string doc = classDoc();
    py::class_<LineStyle> style(m, "LineStyle", doc.c_str());
    style.def(py::init([](const py::args& args, const py::kwargs& kwargs) {
        constexpr std::size_t kMost = sizeof kPositional / sizeof kPositional[0];
        if (args.size() > kMost) throw py::type_error("LineStyle() takes at most 8 positional arguments (width, color, kinds, crease_angle, depth_threshold, quality, priority, enabled)");
        py::dict keys;
        for (std::size_t i = 0; i < args.size(); ++i) keys[kPositional[i]] = args[i];
        for (const auto& item : kwargs) {
            const std::string given = item.first.cast<std::string>();
            const Field<LineStyle>* f = fieldNamed(given);
            if (!f) throw py::type_error("LineStyle() got an unexpected keyword argument '" + given + "' (known: " + keywordNames() + ")");
            if (keys.contains(f->key)) throw py::type_error("LineStyle() got multiple values for argument '" + given + "'");
            keys[f->key] = item.second;
        }
        LineStyle s;
        readKeys(s, keys);  // a block given: the lines on unless enabled=False
        return s;
    }), "Every key by keyword (or the first eight by position), within the scene file's limits, else celray.Error.");
    for (const Field<LineStyle>& f : kLineFields) {
        if (f.role == FieldRole::Derived) continue;
        const Field<LineStyle>* field = &f;  // the table is static: its entries outlive the module
        style.def_property(
            snakeCase(f.key).c_str(), [field](const LineStyle& s) { return valueOf(*field, s); },
            [field](LineStyle& s, const py::object& value) {
                LineStyle changed = s;
                const bool enabled = changed.enabled;
                py::dict keys;
                keys[field->key] = value;
                readKeys(changed, keys);
                if (std::string(field->key) != "enabled") changed.enabled = enabled;  // setting a key is not giving a block
                s = changed;
            },
            fieldDoc(f).c_str());
    }
    style.def("__repr__", [](const LineStyle& s) {
        return "celray.LineStyle(width=" + py::repr(py::float_(s.width)).cast<std::string>() + ", color=" +
               py::repr(fromVec3(s.color)).cast<std::string>() + ", kinds=" + py::repr(kindNames(s.kinds)).cast<std::string>() +
               ", enabled=" + (s.enabled ? "True" : "False") + ")";
    });
}

}  // namespace celray::python
