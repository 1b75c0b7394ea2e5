#include <celray/toon_model.hpp>

#include <algorithm>
#include <cmath>

namespace celray {

namespace {

// GLSL's mix written out, so toon.frag (GENERAL_MODEL) can spell the same operations in the same order.
glm::vec3 blend(const glm::vec3& a, const glm::vec3& b, float t) { return a * (1.0f - t) + b * t; }

// The weight of the upper side of an edge at `edge` blended over `width`: a step when the width
// is 0, else a linear ramp from edge - width/2 to edge + width/2.
float edgeWeight(float value, float edge, float width) {
    if (!(width > 0.0f)) return value > edge ? 1.0f : 0.0f;
    const float t = (value - (edge - width * 0.5f)) / width;
    return std::min(std::max(t, 0.0f), 1.0f);
}

// The lowest band's colour is the shadow colour when one is set.
glm::vec3 lowestColor(const ToonModel& model, const ToonModelInput& in, const glm::vec3& own) {
    if (model.shadowMode == ShadowColorMode::Color) return model.shadowColor;
    if (model.shadowMode == ShadowColorMode::Tint) return in.diffuse * model.shadowColor;
    return own;
}

glm::vec3 bandColor(const ToonModel& model, const ToonModelInput& in, int k) {
    const ToonModelBand& band = model.bands[std::size_t(k)];
    const glm::vec3 own = band.hasColor ? band.color : in.ambient + in.diffuse * band.level;
    if (k == 0) return lowestColor(model, in, own);
    return own * in.lightColor;  // the light's colour on the lit bands
}

glm::vec3 rampColor(const ToonModel& model, const ToonModelInput& in) {
    const int n = int(model.ramp.size());
    if (n == 1) return in.ambient + in.diffuse * model.ramp[0];
    const float x = std::min(std::max(in.intensity, 0.0f), 1.0f) * float(n - 1);
    const int i = std::min(int(std::floor(x)), n - 2);
    const float t = x - float(i);
    return in.ambient + in.diffuse * blend(model.ramp[std::size_t(i)], model.ramp[std::size_t(i) + 1], t);
}

// The bands with their softness: flat inside a band, a linear blend across an edge.
glm::vec3 bandsColor(const ToonModel& model, const ToonModelInput& in) {
    const int b = toonModelBand(model, in.intensity);
    const int n = int(model.bands.size());
    const float w = model.softness;
    if (w > 0.0f) {
        const float half = w * 0.5f;
        if (b >= 1 && in.intensity < model.bands[std::size_t(b)].above + half)
            return blend(bandColor(model, in, b - 1), bandColor(model, in, b), edgeWeight(in.intensity, model.bands[std::size_t(b)].above, w));
        if (b + 1 < n && in.intensity > model.bands[std::size_t(b) + 1].above - half)
            return blend(bandColor(model, in, b), bandColor(model, in, b + 1), edgeWeight(in.intensity, model.bands[std::size_t(b) + 1].above, w));
    }
    return bandColor(model, in, b);
}

}  // namespace

int toonModelBand(const ToonModel& model, float intensity) {
    int b = 0;
    for (std::size_t i = 1; i < model.bands.size(); ++i)
        if (intensity > model.bands[i].above) b = int(i);
    return b;
}

glm::vec3 toonModelColor(const ToonModel& model, const ToonModelInput& in) {
    if (in.silhouette) return glm::vec3(0.0f);
    // Neither bands nor texels: a ramp whose file was never read (loadToonRamp); no band to index.
    if (model.bands.empty() && model.ramp.empty()) return in.ambient + in.diffuse;
    glm::vec3 color;
    const bool lowest = in.shadowed || (model.ramp.empty() ? false : !(in.intensity > 0.0f));
    if (!model.ramp.empty()) {
        // A ramp is one band: the shadow colour takes the shadowed and unlit points.
        color = lowest && model.shadowMode != ShadowColorMode::None ? lowestColor(model, in, glm::vec3(0.0f)) : rampColor(model, in);
        if (!lowest) color = color * in.lightColor;
    } else {
        // A shadowed point is flat lowest band, whatever the softness at the first edge.
        color = in.shadowed ? bandColor(model, in, 0) : bandsColor(model, in);
    }
    const ToonHighlight& h = model.highlight;
    if (h.enabled && !in.shadowed) {
        const float s = edgeWeight(in.intensity, h.threshold, h.softness);
        if (s > 0.0f) {
            glm::vec3 spot = h.hasColor ? h.color : color * h.multiplier;
            if (!h.allowDarker) spot = glm::max(spot, color);
            color = s >= 1.0f ? spot : blend(color, spot, s);
        }
    }
    const ToonRim& r = model.rim;
    if (r.enabled && (!r.litSideOnly || in.intensity > 0.0f)) {
        // The rim's weight rises as N.V falls below the threshold.
        const float s = 1.0f - edgeWeight(in.facing, r.threshold, r.width);
        if (s > 0.0f) color = s >= 1.0f ? r.color : blend(color, r.color, s);
    }
    return color;
}

std::vector<float> toonModelIntensityEdges(const ToonModel& model) {
    std::vector<float> edges;
    const auto addEdge = [&edges](float at, float width) {
        if (width > 0.0f) {
            edges.push_back(at - width * 0.5f);
            edges.push_back(at + width * 0.5f);
        } else {
            edges.push_back(at);
        }
    };
    for (std::size_t i = 1; i < model.bands.size(); ++i) addEdge(model.bands[i].above, model.softness);
    if (model.highlight.enabled) addEdge(model.highlight.threshold, model.highlight.softness);
    if (usesRamp(model) || (model.rim.enabled && model.rim.litSideOnly)) edges.push_back(0.0f);
    return edges;
}

std::vector<float> toonModelFacingEdges(const ToonModel& model) {
    std::vector<float> edges;
    if (!model.rim.enabled) return edges;
    if (model.rim.width > 0.0f) {
        edges.push_back(model.rim.threshold - model.rim.width * 0.5f);
        edges.push_back(model.rim.threshold + model.rim.width * 0.5f);
    } else {
        edges.push_back(model.rim.threshold);
    }
    return edges;
}

}  // namespace celray
