#pragma once
// The toon look's free parameters. The "seed" preset is the report's GLSL, quirks included; "point"
// changes only the lighting mode. "cel" and "soft" have the general model (toon_model.hpp), a
// computation of its own; without one the seed's computation runs unchanged.
#include <optional>
#include <string>
#include <vector>

#include <celray/lines.hpp>
#include <celray/toon_model.hpp>

namespace celray {

enum class LightingMode {
    // The seed's quirk: the light's view-space position is used as a direction from the origin of
    // view space (the eye), whatever point is shaded.
    Seed,
    // The physically intended variant: L = normalize(light - P) for a point light (w = 1),
    // the light's direction for a directional one (w = 0).
    Point,
};

struct ToonPreset {
    std::string name = "seed";
    LightingMode lighting = LightingMode::Seed;
    float silhouetteThreshold = 0.2f;  // N.V at or under this is the black line
    float bandThreshold = 0.2f;        // intensity above this (and under highlight) is the mid band
    float highlightThreshold = 0.97f;  // intensity above this multiplies by shininess
    float midScale = 0.7f;
    float lowScale = 0.3f;
    // The seed's N.V line; false draws no pixel black for facing the other way (feature lines
    // replace it). Both back ends read the cutoff through silhouetteCutoff().
    bool silhouetteLine = true;
    // The N.V line and the general model's rim paint flat triangles too (a ground plane seen at a
    // grazing angle turns black or rim-coloured): the seed's look. The other presets bound both to
    // curved shading, where a low N.V is a surface turning away rather than a face's own slant.
    bool grazingFlat = true;
    // The look is the seed's or the general model's: empty, the numbers above are the whole look
    // (the seed's computation, bit for bit); set, the general model (toon_model.hpp) draws the
    // bands, reading the thresholds above only where it says so. An optional rather than a variant
    // of two looks because both share every number above (lighting, the N.V line, the fill lights'
    // bandThreshold): a host writes `toon.model.emplace()` or `if (toon.model) toon.model->rim...`.
    std::optional<ToonModel> model;
    // The preset turns the feature lines on unless the scene's "lines" key says otherwise.
    bool featureLines = false;
    // The kinds those lines draw where the scene's "lines" block names none (cel adds contour).
    std::uint8_t lineKinds = kLineDefaultKinds;
};

inline constexpr const char* kLightingModeNames[] = {"seed", "point"};

// The toon block's own keys (parameter_table.hpp), the model's (toon_model.hpp) after them. The
// five numbers are the seed's uniforms under their own names (phong.frag, toon.frag).
inline constexpr std::array<Field<ToonPreset>, 9> kToonPresetFields = {
    fields::custom<ToonPreset>("preset", FieldType::Enum, "the built-in look the other keys override"),
    fields::choice<&ToonPreset::lighting>("lighting", kLightingModeNames,
                                          "seed: the light's view-space position as a direction from the eye (the seed's quirk); point: L = normalize(light - P)"),
    fields::number("silhouetteThreshold", &ToonPreset::silhouetteThreshold, fromBelow(0, 1), "N.V at or under this is the black line"),
    fields::number("bandThreshold", &ToonPreset::bandThreshold, fromBelow(0, 1), "intensity above this (and under highlightThreshold) is the mid band"),
    fields::number("highlightThreshold", &ToonPreset::highlightThreshold, between(0, 1), "intensity above this multiplies by shininess"),
    fields::number("midScale", &ToonPreset::midScale, anyFinite(), "the mid band's factor"),
    fields::number("lowScale", &ToonPreset::lowScale, anyFinite(), "the low band's factor"),
    fields::flag("silhouetteLine", &ToonPreset::silhouetteLine, "the seed's N.V line; false draws no pixel black for facing away"),
    fields::flag("grazingFlat", &ToonPreset::grazingFlat,
                 "the N.V line and the rim also paint flat triangles (all three vertex normals parallel) seen at a grazing angle; "
                 "true in seed only"),
};

// The threshold the shading compares N.V with: the preset's, or -1 (never: N.V is clamped at 0)
// when the silhouette line is off.
inline float silhouetteCutoff(const ToonPreset& toon) { return toon.silhouetteLine ? toon.silhouetteThreshold : -1.0f; }

// The seed preset first; the returned list is the documented set of names.
const std::vector<ToonPreset>& builtinPresets();

// Throws Error("unknown toon preset \"<name>\" (known: seed, ...)"); callers put the file or
// option it came from in front.
ToonPreset presetByName(const std::string& name);

// "seed" / "point": the scene file's "lighting".
const char* lightingModeName(LightingMode mode);

}  // namespace celray
