#include <celray/toon_preset.hpp>

#include <stdexcept>

namespace celray {

const std::vector<ToonPreset>& builtinPresets() {
    static const std::vector<ToonPreset> presets = [] {
        std::vector<ToonPreset> list;
        list.push_back(ToonPreset{});  // "seed": the report's fragment shader, exactly
        ToonPreset point;
        point.name = "point";
        point.lighting = LightingMode::Point;
        list.push_back(point);
        return list;
    }();
    return presets;
}

ToonPreset presetByName(const std::string& name) {
    std::string known;
    for (const ToonPreset& preset : builtinPresets()) {
        if (preset.name == name) return preset;
        known += (known.empty() ? "" : ", ") + preset.name;
    }
    throw std::invalid_argument("unknown toon preset \"" + name + "\" (known: " + known + ")");
}

const char* lightingModeName(LightingMode mode) {
    return mode == LightingMode::Seed ? "seed" : "point";
}

bool parseLightingMode(const std::string& name, LightingMode& out) {
    if (name == "seed") { out = LightingMode::Seed; return true; }
    if (name == "point") { out = LightingMode::Point; return true; }
    return false;
}

}  // namespace celray
