#include "toon/shading/toon_shading.hpp"

#include <cmath>
#include <cstddef>

#include "toon/shading/shade_point.hpp"

namespace celray {

namespace {

shade::Xyz<float> xyz(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// The geometry stage (shade_geometry.inc), the one the tracer's lanes run, for one hit record.
shade::LitPoint<float, bool> litPointOf(const HitRecord& hit, const ToonPreset& preset, const LightView& key) {
    return shade::litPoint<float, bool>(hit.lightView, preset.lighting, key, silhouetteCutoff(preset), xyz(hit.normalView),
                                        xyz(hit.positionView), hit.flat && !preset.grazingFlat, hit.parallelView);
}

// The colour's inputs after the shadow test, and the sample's other fields.
shade::ShadeInput<float, bool> colourInput(const shade::LitPoint<float, bool>& lit, const HitRecord& hit, const Material& material,
                                           const glm::vec3& diffuse, ToonSample& out) {
    out.intensity = hit.shadowed ? 0.0f : lit.intensity;
    out.facing = lit.facing;
    out.silhouette = lit.silhouette;
    shade::ShadeInput<float, bool> in;
    in.intensity = out.intensity;
    in.facing = lit.facing;
    in.shadowed = hit.shadowed;
    in.silhouette = lit.silhouette;
    in.spared = lit.spared;
    in.ambient = shade::rgbOf<float>(material.ambientColor);
    in.diffuse = shade::rgbOf<float>(diffuse);
    in.shininess = material.shininess;
    return in;
}

}  // namespace

glm::vec3 lightDirectionView(const glm::vec4& lightView, const glm::vec3& positionView, LightingMode mode) {
    const shade::Xyz<float> l = shade::towardsKeyLight(lightView, mode, xyz(positionView));
    return glm::vec3(l.x, l.y, l.z);
}

bool flatShading(const glm::vec3& n0, const glm::vec3& n1, const glm::vec3& n2) {
    const float n[9] = {n0.x, n0.y, n0.z, n1.x, n1.y, n1.z, n2.x, n2.y, n2.z};
    return shade::flatTriangle<float, bool>(n);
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
    ToonSample out;
    const shade::ShadeInput<float, bool> in = colourInput(litPointOf(hit, preset, key), hit, material, material.diffuseColor, out);
    out.color = shade::toVec3(shade::shadePoint(preset, lightColor, in, true));
    out.band = bandOf(out.intensity, preset);
    return out;
}

ToonSample shadeToonModel(const HitRecord& hit, const Material& material, const ToonPreset& preset, const glm::vec3& lightColor,
                          const LightView& key) {
    ToonSample out;
    const shade::ShadeInput<float, bool> in = colourInput(litPointOf(hit, preset, key), hit, material, material.diffuseColor, out);
    out.color = shade::toVec3(shade::modelColor(*preset.model, in, lightColor, true));
    out.band = bandOf(out.intensity, preset);
    return out;
}

ToonSample shadePixel(const HitRecord& hit, const Material& material, const glm::vec3& textureColor, const ToonPreset& preset,
                      const glm::vec3& lightColor, const LightView& key, const std::vector<LightView>& fills,
                      const std::vector<bool>& fillBlocked) {
    ToonSample out;
    const shade::LitPoint<float, bool> lit = litPointOf(hit, preset, key);
    const glm::vec3 diffuse = material.diffuseColor * textureColor;  // the texture's one product
    const shade::ShadeInput<float, bool> in = colourInput(lit, hit, material, diffuse, out);
    shade::Rgb<float> colour = shade::shadePoint(preset, lightColor, in, true);
    if (!lit.silhouette) {
        for (std::size_t i = 0; i < fills.size(); ++i) {
            const bool blocked = i < fillBlocked.size() && fillBlocked[i];
            const float weight = blocked ? 0.0f
                                         : shade::fillWeight(fills[i], lit.normal.x, lit.normal.y, lit.normal.z, hit.positionView.x,
                                                             hit.positionView.y, hit.positionView.z, preset.bandThreshold);
            colour = shade::withFillTerm(colour, in.diffuse, fills[i].radiance, weight);
        }
    }
    out.color = shade::toVec3(colour);
    out.band = bandOf(out.intensity, preset);
    return out;
}

unsigned char quantizeUnorm8(float value) {
    if (!(value > 0.0f)) return 0;  // also catches NaN
    if (value >= 1.0f) return 255;
    return static_cast<unsigned char>(std::lrint(value * 255.0f));
}

}  // namespace celray
