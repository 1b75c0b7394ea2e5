#pragma once
// The seed's fragment shader as a pure function. Every value is float, in the order GLSL computes
// it, so that a traced pixel and a rasterised one round the same way.
#include <vector>

#include <glm/glm.hpp>

#include "toon/shading/fill_light.hpp"
#include "toon/shading/hit_record.hpp"
#include "toon/shading/key_light.hpp"
#include <celray/material.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

enum class ToonBand : unsigned char { Low = 0, Mid = 1, Highlight = 2 };

struct ToonSample {
    glm::vec3 color{0.0f};  // unclamped linear output, as fragColor.rgb before the framebuffer clamps it
    float intensity = 0.0f; // max(0, N.L) (times the key light's intensity and cone), zero when shadowed
    float facing = 0.0f;    // max(0, N.V), the silhouette test's value
    ToonBand band = ToonBand::Low;
    bool silhouette = false;
};

// Unit direction towards the light in view space for the given mode. In Seed mode it does not
// depend on the shaded point; shadow rays follow the same direction so they test what is shaded.
glm::vec3 lightDirectionView(const glm::vec4& lightView, const glm::vec3& positionView, LightingMode mode);

ToonBand bandOf(float intensity, const ToonPreset& preset);

// A triangle's shading is flat: its vertex normals are parallel (shade_geometry.inc's flatTriangle,
// the test the tracer's lanes make), so HitRecord::flat.
bool flatShading(const glm::vec3& n0, const glm::vec3& n1, const glm::vec3& n2);

// With the preset's general model on this is shadeToonModel(); lightColor is read by it only. The
// key light's intensity and cone scale the band intensity (key_light.hpp); the default is the seed's.
ToonSample shadeToon(const HitRecord& hit, const Material& material, const ToonPreset& preset,
                     const glm::vec3& lightColor = glm::vec3(1.0f), const LightView& key = {});

// The general model (toon_model.hpp) after the same light, normal and N.V computation as the seed.
ToonSample shadeToonModel(const HitRecord& hit, const Material& material, const ToonPreset& preset, const glm::vec3& lightColor,
                          const LightView& key = {});

// A whole sample's colour, as the tracer's lanes compute it, through the same templates: the key
// light's toon colour (seed or general model; intensity, spot cone, hit.shadowed) with the diffuse
// colour times `textureColor` (the diffuse texture at the point; white when untextured), then each
// fill light's term in list order unless the N.V line covers the point (fill_light.hpp), none
// where fillBlocked[i] (its shadow ray was blocked; missing entries are not). The other fields are
// shadeToon's.
ToonSample shadePixel(const HitRecord& hit, const Material& material, const glm::vec3& textureColor, const ToonPreset& preset,
                      const glm::vec3& lightColor, const LightView& key, const std::vector<LightView>& fills,
                      const std::vector<bool>& fillBlocked = {});

// The framebuffer's conversion of one channel: clamp to [0,1], scale to 255, round to nearest.
unsigned char quantizeUnorm8(float value);

}  // namespace celray
