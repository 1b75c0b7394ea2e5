#include <celray/toon_model.hpp>

#include "toon/shading/shade_point.hpp"

#include <algorithm>
#include <cmath>

namespace celray {

int toonModelBand(const ToonModel& model, float intensity) {
    int b = 0;
    for (std::size_t i = 1; i < model.bands.size(); ++i)
        if (intensity > model.bands[i].above) b = int(i);
    return b;
}

glm::vec3 toonModelColor(const ToonModel& model, const ToonModelInput& in) {
    shade::ShadeInput<float, bool> point;
    point.intensity = in.intensity;
    point.facing = in.facing;
    point.shadowed = in.shadowed;
    point.silhouette = in.silhouette;
    point.spared = false;  // a point handed in alone has no triangle to be flat: the rim is never bounded here
    point.ambient = shade::rgbOf<float>(in.ambient);
    point.diffuse = shade::rgbOf<float>(in.diffuse);
    point.shininess = 0.0f;  // the seed's highlight factor; the model has its own highlight
    return shade::toVec3(shade::modelColor(model, point, in.lightColor, true));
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
    // A ramp's lowest band, and a rim kept to the lit side, start where the intensity leaves 0.
    if (usesRamp(model) || model.rim.enabled) edges.push_back(0.0f);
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
