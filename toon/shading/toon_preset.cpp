#include <celray/toon_preset.hpp>

#include <celray/error.hpp>
#include "toon/shading/setting_names.hpp"

namespace celray {

namespace {

ToonModelBand levelBand(float above, float level) {
    ToonModelBand band;
    band.above = above;
    band.level = level;
    return band;
}

// Flat two-tone bands with cool tinted shadows, a hard white highlight and a rim (on the lit side
// only, the rim's default); the feature lines draw the outline instead of the seed's N.V line.
ToonPreset celPreset() {
    ToonPreset cel;
    cel.name = "cel";
    cel.lighting = LightingMode::Point;
    cel.silhouetteLine = false;
    cel.featureLines = true;
    cel.lineKinds = kLineDefaultKinds | kLineContour;
    cel.grazingFlat = false;
    ToonModel& m = cel.model.emplace();
    // Shadow (the tint), a half-lit band and the full one: a lit cube shows three faces, not one
    // lit colour twice.
    m.bands = {levelBand(0.0f, 1.0f), levelBand(0.3f, 0.75f), levelBand(0.7f, 1.0f)};
    m.softness = 0.02f;
    m.shadowMode = ShadowColorMode::Tint;
    m.shadowColor = glm::vec3(0.45f, 0.45f, 0.65f);
    m.highlight.enabled = true;
    m.highlight.threshold = 0.96f;
    m.highlight.hasColor = true;
    m.highlight.color = glm::vec3(1.0f);
    m.rim.enabled = true;
    m.rim.threshold = 0.25f;
    m.rim.width = 0.04f;
    m.rim.color = glm::vec3(1.0f, 0.95f, 0.85f);
    return cel;
}

// Three bands blended wide, warm shadows, no highlight or rim, the seed's N.V line kept.
ToonPreset softPreset() {
    ToonPreset soft;
    soft.name = "soft";
    soft.lighting = LightingMode::Point;
    soft.grazingFlat = false;
    ToonModel& m = soft.model.emplace();
    m.bands = {levelBand(0.0f, 0.3f), levelBand(0.3f, 0.65f), levelBand(0.7f, 1.0f)};
    m.softness = 0.15f;
    m.shadowMode = ShadowColorMode::Tint;
    m.shadowColor = glm::vec3(0.55f, 0.4f, 0.45f);
    return soft;
}

}  // namespace

const std::vector<ToonPreset>& builtinPresets() {
    static const std::vector<ToonPreset> presets = [] {
        std::vector<ToonPreset> list;
        list.push_back(ToonPreset{});  // "seed": the report's fragment shader, exactly
        ToonPreset point;
        point.name = "point";
        point.lighting = LightingMode::Point;
        point.grazingFlat = false;  // the N.V line on curved shading only
        list.push_back(point);
        list.push_back(celPreset());
        list.push_back(softPreset());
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
    throw Error("unknown toon preset \"" + echoed(name) + "\" (known: " + known + ")");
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
