#pragma once
// The general toon model: flat bands or a ramp, band softness, a shadow colour, a stylized
// highlight and a rim, with the light's colour on the lit bands. The "seed" and "point" presets
// have none (ToonPreset::model is empty), their shading the seed's own computation; the scene
// file's keys and the formulas are documented in scenes/README.md ("The general toon model").
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/parameter_table.hpp>
#include <celray/toon_ao.hpp>

namespace celray {

// One band: every intensity above `above` (up to the next band's `above`) shades flat, either
// with a fixed colour or as ambient + diffuse * level (the seed's formula at one fixed intensity).
struct ToonModelBand {
    float above = 0.0f;
    bool hasColor = false;
    glm::vec3 color{0.0f};  // when hasColor
    float level = 1.0f;     // otherwise
};

enum class ShadowColorMode { None, Color, Tint };

struct ToonHighlight {
    bool enabled = false;
    float threshold = 0.95f;  // intensity above which the highlight shows: its size
    float softness = 0.0f;    // blend width in intensity around the threshold: its edge's shape
    bool hasColor = false;    // a colour of its own, else the band colour times `multiplier`
    glm::vec3 color{1.0f};
    float multiplier = 1.5f;
    bool allowDarker = false;  // false: never darker than the band under it (per channel)
};

struct ToonRim {
    bool enabled = false;
    float threshold = 0.3f;  // N.V below which the rim shows
    float width = 0.0f;      // blend width in N.V around the threshold
    glm::vec3 color{1.0f};
    bool litSideOnly = true;  // only where the light reaches (intensity > 0 after the shadow test)
    float power = 1.0f;       // exponent on the rim's falloff weight: above 1 it hugs the silhouette
};

// The limits the GLSL's uniform arrays are sized for (toon.frag, which the raster back end compiles with these numbers).
constexpr int kMaxToonBands = 16;
constexpr int kMaxRampTexels = 256;

struct ToonModel {
    std::vector<ToonModelBand> bands;  // ascending `above`, the first at 0; empty when a ramp is set
    std::string rampPath;              // the ramp's image file, for messages and the report
    std::vector<glm::vec3> ramp;       // the ramp's texels (levels per channel), left to right
    float softness = 0.0f;             // blend width in intensity between neighbouring bands
    ShadowColorMode shadowMode = ShadowColorMode::None;
    glm::vec3 shadowColor{0.0f};  // the colour (Color) or the diffuse colour's tint (Tint)
    ToonHighlight highlight;
    ToonRim rim;
    ToonAmbientOcclusion ao;  // stepped ambient occlusion (toon_ao.hpp), traced only
};

// The fields of the blocks above (parameter_table.hpp): the keys of toon.bands[i], toon.highlight
// and toon.rim, in the order the scene file documents them.
inline constexpr std::array<Field<ToonModelBand>, 4> kBandFields = {
    fields::number("above", &ToonModelBand::above, between(0, 1), "the intensity above which the band starts (the first band's is 0)"),
    fields::color("color", &ToonModelBand::color, atLeast(0), "a flat colour; give exactly one of color and level", false, FieldRole::Custom),
    fields::number("level", &ToonModelBand::level, atLeast(0), "the seed's formula at one intensity: ambient + diffuse * level"),
    fields::flag("hasColor", &ToonModelBand::hasColor, "the band has a colour of its own", false, FieldRole::Derived),
};

inline constexpr std::array<Field<ToonHighlight>, 7> kHighlightFields = {
    fields::flag("enabled", &ToonHighlight::enabled, "false: no highlight (a block given turns it on)", true),
    fields::number("threshold", &ToonHighlight::threshold, between(0, 1), "intensity above which the highlight shows: its size", "", true),
    fields::number("softness", &ToonHighlight::softness, between(0, 1), "blend width in intensity around the threshold: its edge's shape", "", true),
    fields::color("color", &ToonHighlight::color, atLeast(0), "a colour of its own (else the band colour times multiplier)", true, FieldRole::Custom),
    fields::number("multiplier", &ToonHighlight::multiplier, atLeast(0), "the band colour times this, instead of a colour", "", true),
    fields::flag("allowDarker", &ToonHighlight::allowDarker, "true lets the highlight be darker than the band under it", true),
    fields::flag("hasColor", &ToonHighlight::hasColor, "color was given (multiplier otherwise)", true, FieldRole::Derived),
};

inline constexpr std::array<Field<ToonRim>, 6> kRimFields = {
    fields::flag("enabled", &ToonRim::enabled, "false: no rim (a block given turns it on)", true),
    fields::number("threshold", &ToonRim::threshold, between(0, 1), "N.V at or under which the rim shows", "", true),
    fields::number("width", &ToonRim::width, between(0, 1), "blend width in N.V around the threshold", "", true),
    fields::color("color", &ToonRim::color, atLeast(0), "the rim's colour", true),
    fields::flag("litSideOnly", &ToonRim::litSideOnly, "only where the intensity after the shadow test is above 0", true),
    fields::number("power", &ToonRim::power, FieldRange{0, 16, true, false}, "exponent on the rim's weight: above 1 it thins toward the silhouette, 1 is linear", "", true),
};

inline constexpr const char* kShadowModeNames[] = {"none", "color", "tint"};

// The model's keys an object's or a material's own "toon" block may set, over the scene's model
// (both back ends switch the model per object and slot: the lanes of a packet, the raster's
// draws). Not the ramp (loaded data, one per scene) nor ao (its rays are the scene's), nor the
// preset's own keys (the lighting rule and the seed's numbers hold for the whole image).
inline constexpr const char* kToonOverrideKeys[] = {"bands", "softness", "shadowColor", "shadowTint", "highlight", "rim"};

// The model's own keys in the toon block (after the preset's, toon_preset.hpp).
inline constexpr std::array<Field<ToonModel>, 9> kToonModelFields = {
    fields::custom<ToonModel>("bands", FieldType::List, "flat bands, dark to bright: each {above, color or level}"),
    fields::custom<ToonModel>("ramp", FieldType::String, "a 1-D image (N x 1 or 1 x N, N <= 256) indexed by intensity instead of bands"),
    fields::number("softness", &ToonModel::softness, between(0, 1), "blend width in intensity across each band edge", "", true),
    fields::color("shadowColor", &ToonModel::shadowColor, atLeast(0), "the colour of the lowest band and of shadowed points", true, FieldRole::Custom),
    fields::color("shadowTint", &ToonModel::shadowColor, atLeast(0), "the same as diffuse x tint; one of shadowColor and shadowTint", false, FieldRole::Custom),
    fields::custom<ToonModel>("highlight", FieldType::Block, "the stylized highlight (toon.highlight.*)"),
    fields::custom<ToonModel>("rim", FieldType::Block, "the rim light (toon.rim.*)"),
    fields::custom<ToonModel>("ao", FieldType::Block, "stepped ambient occlusion, traced only (toon.ao.*)"),
    fields::choice<&ToonModel::shadowMode>("shadowMode", kShadowModeNames, "which of shadowColor and shadowTint was given", true, FieldRole::Derived),
};

// Throws Error("<source>: <path>.<key>: what is wrong") when the model breaks one of its rules
// (band count and order, ranges, colours, overlapping blends). The scene reader calls it with path
// "toon"; every render entry point calls it for a Scene built in code (when the preset has a model).
void validateToonModel(const ToonModel& model, const std::string& source, const std::string& path = "toon");

// Whether the model shades from a ramp (read or still to be read) rather than bands.
inline bool usesRamp(const ToonModel& model) { return !model.ramp.empty() || !model.rampPath.empty(); }

// What the colour stage knows about one visible point (after the shadow test).
struct ToonModelInput {
    float intensity = 0.0f;  // max(0, N.L), 0 when shadowed
    float facing = 0.0f;     // max(0, N.V)
    bool shadowed = false;
    bool silhouette = false;  // the seed's N.V line (ToonPreset::silhouetteLine) covers the point
    glm::vec3 ambient{0.0f}, diffuse{0.0f};  // the material's (diffuse already textured)
    glm::vec3 lightColor{1.0f};
};

// The colour of one point under the general model (unclamped linear).
glm::vec3 toonModelColor(const ToonModel& model, const ToonModelInput& in);

// Which band the intensity falls in: 0 is the lowest. A ramp has one band.
int toonModelBand(const ToonModel& model, float intensity);

// The values where the colour jumps (hard band edges, a hard highlight edge) or bends (the ends of
// a blend): a last-bit difference there changes the picture, so `celray compare` explains a pixel
// whose value lies that close to one of them as a boundary.
std::vector<float> toonModelIntensityEdges(const ToonModel& model);
std::vector<float> toonModelFacingEdges(const ToonModel& model);

}  // namespace celray
