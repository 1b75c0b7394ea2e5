#include "toon/scene/scene_lines.hpp"

#include <set>

#include "toon/shading/setting_names.hpp"

namespace celray {

namespace {

void readKinds(const ObjectReader& r, LineStyle& style) {
    if (!r.has("kinds")) return;
    const json& v = r.at("kinds");
    const std::string path = r.join("kinds");
    const std::string expected = "expected an array of line kinds (outline, crease, depth, material)";
    if (!v.is_array()) r.fail(path, expected + ", got " + ObjectReader::typeName(v));
    std::uint8_t kinds = kLineNone;
    for (const json& e : v) {
        if (!e.is_string()) r.fail(path, expected + ", got an element that is " + ObjectReader::typeName(e));
        const LineKind kind = parseLineKind(e.get<std::string>());
        if (kind == kLineNone) r.fail(path, "unknown line kind \"" + e.get<std::string>() + "\" (known: outline, crease, depth, material)");
        if (kinds & kind) r.fail(path, "\"" + e.get<std::string>() + "\" is listed twice");
        kinds = std::uint8_t(kinds | kind);
    }
    style.kinds = kinds;
}

void checkRange(const ObjectReader& r, const char* key, float value, float low, float high, const char* what) {
    if (!(value >= low && value <= high)) r.fail(r.join(key), what);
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
    r.boolean("enabled", style.enabled);
    r.number("width", style.width);
    checkRange(r, "width", style.width, 0.25f, 64.0f, "must be between 0.25 and 64 pixels");
    if (r.has("color")) {
        r.vec3("color", style.color);
        for (int i = 0; i < 3; ++i) checkRange(r, "color", style.color[i], 0.0f, 1.0f, "components must be in [0, 1]");
    }
    readKinds(r, style);
    r.number("creaseAngle", style.creaseAngle);
    checkRange(r, "creaseAngle", style.creaseAngle, 0.0f, 180.0f, "must be between 0 and 180 degrees");
    r.number("depthThreshold", style.depthThreshold);
    checkRange(r, "depthThreshold", style.depthThreshold, 1e-6f, 1e6f, "must be between 1e-6 and 1e6 (a depth jump relative to the distance from the eye)");
    r.integer("quality", style.quality);
    if (style.quality < 1 || style.quality > 4) r.fail(r.join("quality"), "must be 1, 2, 3 or 4");
    std::vector<std::string> known = {"enabled", "width", "color", "kinds", "creaseAngle", "depthThreshold", "quality"};
    if (allowPriority) {
        r.integer("priority", style.priority);
        known.push_back("priority");
    }
    r.rejectUnknownKeys(known);
}

}  // namespace celray
