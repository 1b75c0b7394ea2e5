#include "toon/shading/toon_shading.hpp"

#include <cmath>

#include "toon/shading/shade_point.hpp"

namespace celray {

namespace {
// GLSL's normalize of a zero vector is undefined; returning zero keeps the result finite so it
// lands in the silhouette branch instead of poisoning a float image with NaN.
glm::vec3 safeNormalize(const glm::vec3& v) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 0.0f) || !std::isfinite(len2)) return glm::vec3(0.0f);
    return v / std::sqrt(len2);
}
}  // namespace

glm::vec3 lightDirectionView(const glm::vec4& lightView, const glm::vec3& positionView, LightingMode mode) {
    const glm::vec3 light(lightView);
    if (mode == LightingMode::Point && lightView.w != 0.0f) return safeNormalize(light - positionView);
    return safeNormalize(light);
}

ToonBand bandOf(float intensity, const ToonPreset& preset) {
    if (preset.model) {
        // The general model's bands map onto the three categories: the lowest band, the highlight
        // when there is one, anything else mid.
        const ToonHighlight& h = preset.model->highlight;
        if (h.enabled && intensity > h.threshold) return ToonBand::Highlight;
        return toonModelBand(*preset.model, intensity) == 0 && !usesRamp(*preset.model) ? ToonBand::Low : ToonBand::Mid;
    }
    if (intensity > preset.highlightThreshold) return ToonBand::Highlight;
    // Exactly at the highlight threshold the seed's two tests both fail and the pixel is low band.
    if (intensity > preset.bandThreshold && intensity < preset.highlightThreshold) return ToonBand::Mid;
    return ToonBand::Low;
}

ToonSample shadeToon(const HitRecord& hit, const Material& material, const ToonPreset& preset, const glm::vec3& lightColor,
                     const LightView& key) {
    if (preset.model) return shadeToonModel(hit, material, preset, lightColor, key);
    ToonSample out;
    const glm::vec3 normal = safeNormalize(hit.normalView);
    const glm::vec3 lightDir = lightDirectionView(hit.lightView, hit.positionView, preset.lighting);
    float intensity = std::fmax(0.0f, glm::dot(normal, lightDir));
    if (key.scales) intensity = keyLightIntensity(key, intensity, hit.positionView);
    if (hit.shadowed) intensity = 0.0f;

    const glm::vec3 viewDir = safeNormalize(-hit.positionView);
    const float facing = std::fmax(0.0f, glm::dot(normal, viewDir));
    out.silhouette = facing <= silhouetteCutoff(preset);
    shade::ShadeInput<float, bool> in;
    in.intensity = intensity;
    in.facing = facing;
    in.shadowed = hit.shadowed;
    in.silhouette = out.silhouette;
    in.ambient = shade::rgbOf<float>(material.ambientColor);
    in.diffuse = shade::rgbOf<float>(material.diffuseColor);
    in.shininess = material.shininess;
    const glm::vec3 color = shade::toVec3(shade::seedColor(preset, in));
    out.color = color;
    out.intensity = intensity;
    out.facing = facing;
    out.band = bandOf(intensity, preset);
    return out;
}

ToonSample shadeToonModel(const HitRecord& hit, const Material& material, const ToonPreset& preset, const glm::vec3& lightColor,
                          const LightView& key) {
    ToonSample out;
    const glm::vec3 normal = safeNormalize(hit.normalView);
    const glm::vec3 lightDir = lightDirectionView(hit.lightView, hit.positionView, preset.lighting);
    float intensity = std::fmax(0.0f, glm::dot(normal, lightDir));
    if (key.scales) intensity = keyLightIntensity(key, intensity, hit.positionView);
    if (hit.shadowed) intensity = 0.0f;
    const glm::vec3 viewDir = safeNormalize(-hit.positionView);
    const float facing = std::fmax(0.0f, glm::dot(normal, viewDir));
    out.silhouette = facing <= silhouetteCutoff(preset);
    ToonModelInput in;
    in.intensity = intensity;
    in.facing = facing;
    in.shadowed = hit.shadowed;
    in.silhouette = out.silhouette;
    in.ambient = material.ambientColor;
    in.diffuse = material.diffuseColor;
    in.lightColor = lightColor;
    out.color = toonModelColor(*preset.model, in);
    out.intensity = intensity;
    out.facing = facing;
    out.band = bandOf(intensity, preset);
    return out;
}

unsigned char quantizeUnorm8(float value) {
    if (!(value > 0.0f)) return 0;  // also catches NaN
    if (value >= 1.0f) return 255;
    return static_cast<unsigned char>(std::lrint(value * 255.0f));
}

}  // namespace celray
