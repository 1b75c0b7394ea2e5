#pragma once
// The general toon model: flat bands or a ramp, band softness, a shadow colour, a stylized
// highlight and a rim, with the light's colour on the lit bands. The "seed" and "point" presets
// have none (ToonPreset::model is empty), their shading the seed's own computation; the scene
// file's keys and the formulas are documented in scenes/README.md ("The general toon model").
#include <string>
#include <vector>

#include <glm/glm.hpp>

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
