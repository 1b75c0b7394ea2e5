#include "toon/raster/toon_model_uniforms.hpp"

#include <string>
#include <vector>

namespace celray::raster {

void setToonModelUniforms(const UniformWriter& u, const ToonPreset& toon) {
    if (!toon.model || !u.has("bandSoftness")) return;
    const ToonModel& m = *toon.model;
    std::vector<float> above, level;
    std::vector<int> hasColor;
    std::vector<glm::vec3> colors;
    for (const ToonModelBand& band : m.bands) {
        above.push_back(band.above);
        level.push_back(band.level);
        hasColor.push_back(band.hasColor ? 1 : 0);
        colors.push_back(band.color);
    }
    u.set("bandCount", int(m.bands.size()));
    u.setArray("bandAbove", above);
    u.setArray("bandLevel", level);
    u.setArray("bandHasColor", hasColor);
    u.setArray("bandColors", colors);
    u.set("rampSize", int(m.ramp.size()));
    u.setArray("rampTexels", m.ramp);
    u.set("bandSoftness", m.softness);
    u.set("shadowMode", m.shadowMode == ShadowColorMode::Color ? 1 : m.shadowMode == ShadowColorMode::Tint ? 2 : 0);
    u.set("shadowColor", m.shadowColor);
    const ToonHighlight& h = m.highlight;
    u.set("highlightOn", h.enabled ? 1 : 0);
    u.set("highlightAt", h.threshold);
    u.set("highlightSoftness", h.softness);
    u.set("highlightHasColor", h.hasColor ? 1 : 0);
    u.set("highlightColor", h.color);
    u.set("highlightMultiplier", h.multiplier);
    u.set("highlightAllowDarker", h.allowDarker ? 1 : 0);
    const ToonRim& r = m.rim;
    u.set("rimOn", r.enabled ? 1 : 0);
    u.set("rimThreshold", r.threshold);
    u.set("rimWidth", r.width);
    u.set("rimColor", r.color);
    u.set("rimLitSideOnly", r.litSideOnly ? 1 : 0);
}

}  // namespace celray::raster
