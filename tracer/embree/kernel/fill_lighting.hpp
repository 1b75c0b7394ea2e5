#pragma once
// Private to tracer/: the lights of a scene beyond the key light, added after the key light's toon
// colour by the lane kernels with the rule of toon/shading/fill_light.hpp (shade_point.inc), each
// with a shadow ray of its own where it casts shadows, offset as the key light's. Nothing here
// runs for a scene with one light.
#include <embree3/rtcore.h>

#include <cstddef>
#include <vector>

#include <celray/scene.hpp>
#include "toon/shading/fill_light.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"
#include "tracer/embree/kernel/packet_shading.hpp"

namespace celray {

struct FillLightSetup {
    LightView view;
    ShadowSetup shadow;  // towards the world position (point, spot) or along the unit direction to the light
    bool shadows = false;
};

struct FillLighting {
    std::vector<FillLightSetup> lights;  // in the scene's order: the terms are summed in it
    float bandThreshold = 0.0f;
    bool instances = false;  // occlusion lane by lane (hit_object.hpp: occludedByLane)
};

FillLighting makeFillLighting(const Scene& scene, const glm::mat4& view, float epsilon, bool sceneShadows, bool instances);

// color += the fill lights' terms in every hit lane off the silhouette line. fillShadowed[lane]
// becomes 1 where a light that would have added to the lane was blocked (the comparison's shadow
// class: the raster casts no shadows). Returns the number of shadow rays traced.
std::size_t addFillLights(const FillLighting& fills, RTCScene scene, const PacketSurface& surface, const int* hit,
                          const RTCHit16& hits, PacketColor& color, int* fillShadowed);

}  // namespace celray
