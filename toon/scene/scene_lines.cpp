#include "toon/scene/scene_lines.hpp"

#include <set>

#include <celray/scene_validation.hpp>
#include "toon/scene/field_reader.hpp"
#include "toon/shading/setting_names.hpp"

namespace celray {

namespace {

void readKinds(const ObjectReader& r, LineStyle& style) {
    if (!r.has("kinds")) return;
    const json& v = r.at("kinds");
    const std::string path = r.join("kinds");
    const std::string expected = "expected an array of line kinds (outline, crease, depth, material, contour)";
    if (!v.is_array()) r.fail(path, expected + ", got " + ObjectReader::typeName(v));
    std::uint8_t kinds = kLineNone;
    for (const json& e : v) {
        if (!e.is_string()) r.fail(path, expected + ", got an element that is " + ObjectReader::typeName(e));
        const LineKind kind = parseLineKind(e.get<std::string>());
        if (kind == kLineNone) r.fail(path, "unknown line kind \"" + e.get<std::string>() + "\" (known: outline, crease, depth, material, contour)");
        if (kinds & kind) r.fail(path, "\"" + e.get<std::string>() + "\" is listed twice");
        kinds = std::uint8_t(kinds | kind);
    }
    style.kinds = kinds;
}

}  // namespace

void readLineStyle(const json& value, const std::string& path, const std::string& source, LineStyle& style,
                   bool allowPriority) {
    if (value.is_boolean()) {
        style.enabled = value.get<bool>();
        return;
    }
    if (!value.is_object()) throw fileError(source, path + ": expected true, false or an object of line settings, got " + ObjectReader::typeName(value));
    const ObjectReader r(value, path, source);
    style.enabled = true;
    // Shape and type here; the ranges are validateLineStyle's, the same for a scene built in code.
    for (const Field<LineStyle>& f : kLineFields)
        if (f.role == FieldRole::Key && (allowPriority || std::string(f.key) != "priority")) readField(r, f, style);
    readKinds(r, style);
    std::vector<std::string> known = fieldKeys(kLineFields);
    if (!allowPriority) known.pop_back();  // priority, the table's last
    validateLineStyle(style, source, path);
    r.rejectUnknownKeys(known);
}

}  // namespace celray
