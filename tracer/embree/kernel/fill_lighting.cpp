#include "tracer/embree/kernel/fill_lighting.hpp"

#include <limits>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/kernel/lane_kernels.hpp"

namespace celray {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

FillLighting makeFillLighting(const Scene& scene, const glm::mat4& view, float epsilon, bool sceneShadows, bool instances) {
    FillLighting out;
    out.bandThreshold = scene.toon.bandThreshold;
    out.instances = instances;
    for (std::size_t i = 1; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        FillLightSetup setup;
        setup.view = lightInView(l, view);
        setup.shadow.towardsPoint = l.type != LightType::Directional;
        setup.shadow.lightWorld = l.position;
        setup.shadow.fixedDirection = -glm::normalize(l.direction);
        setup.shadow.epsilon = epsilon;  // the key light's offset
        setup.shadows = l.castsShadows(sceneShadows);
        out.lights.push_back(setup);
    }
    return out;
}

std::size_t addFillLights(const FillLighting& fills, RTCScene scene, const PacketSurface& s, const int* hit, const RTCHit16& hits,
                          PacketColor& color, int* fillShadowed) {
    const LaneKernels& kernels = laneKernels();
    alignas(64) int on[kShadeLanes];
    for (int lane = 0; lane < kShadeLanes; ++lane) on[lane] = hit[lane] && !s.silhouette[lane] ? -1 : 0;
    std::size_t rays = 0;
    for (const FillLightSetup& light : fills.lights) {
        alignas(64) float weight[kShadeLanes];
        alignas(64) int need[kShadeLanes];
        kernels.fillWeights(light.view, fills.bandThreshold, s, on, weight);
        int active = 0;
        for (int lane = 0; lane < kShadeLanes; ++lane) {
            need[lane] = light.shadows && weight[lane] > 0.0f ? -1 : 0;
            active += need[lane] != 0;
        }
        if (active > 0) {
            alignas(64) RTCRay16 ray;
            kernels.fillShadowRays(light.shadow, s, need, hits, ray);
            if (fills.instances) {
                occludedByLane(scene, need, ray);
            } else {
                RTCIntersectContext context;
                rtcInitIntersectContext(&context);
                rtcOccluded16(need, scene, &context, &ray);
            }
            rays += std::size_t(active);
            for (int lane = 0; lane < kShadeLanes; ++lane)
                if (need[lane] && ray.tfar[lane] == -kInf) {
                    weight[lane] = 0.0f;
                    fillShadowed[lane] = 1;
                }
        }
        kernels.addFill(light.view, s, weight, color);
    }
    return rays;
}

}  // namespace celray
