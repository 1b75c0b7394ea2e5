#include "tracer/embree/fill_lighting.hpp"

#include <cmath>
#include <limits>

#include "tracer/embree/hit_object.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Embree's geometric normal, unnormalised and possibly huge or tiny: scaled by its largest
// component before normalising so the offset stays finite and non-zero.
glm::vec3 unitGeometricNormal(const RTCHit16& h, int lane) {
    glm::vec3 n(h.Ng_x[lane], h.Ng_y[lane], h.Ng_z[lane]);
    const float largest = std::fmax(std::fabs(n.x), std::fmax(std::fabs(n.y), std::fabs(n.z)));
    if (!(largest > 0.0f)) return glm::vec3(0.0f, 0.0f, 1.0f);
    n /= largest;
    return glm::normalize(n);
}

// One ray per lane in `need` from the hit point, offset to the light's side, towards the light:
// a segment to a point or spot light, a ray to infinity for a directional one.
void setupRays(const FillLightSetup& light, float epsilon, const PacketSurface& s, const RTCHit16& h, const int* need, RTCRay16& ray) {
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        ray.mask[lane] = 0xFFFFFFFFu;
        ray.id[lane] = unsigned(lane);
        ray.flags[lane] = 0;
        ray.time[lane] = 0.0f;
        ray.tnear[lane] = 0.0f;
        if (!need[lane]) {
            ray.org_x[lane] = ray.org_y[lane] = ray.org_z[lane] = 0.0f;
            ray.dir_x[lane] = ray.dir_y[lane] = 0.0f;
            ray.dir_z[lane] = 1.0f;
            ray.tfar[lane] = -kInf;
            continue;
        }
        const glm::vec3 p(s.worldX[lane], s.worldY[lane], s.worldZ[lane]);
        glm::vec3 d = light.towardsWorld;
        float tfar = kInf;
        if (light.view.type != LightType::Directional) {
            const glm::vec3 e = light.positionWorld - p;
            const float length = glm::length(e);
            d = length > 0.0f ? e / length : glm::vec3(0.0f, 0.0f, 1.0f);
            tfar = length * (1.0f - 1e-4f);  // occluders beyond the light cast no shadow
        }
        const glm::vec3 n = unitGeometricNormal(h, lane);
        const glm::vec3 o = p + n * (glm::dot(n, d) >= 0.0f ? epsilon : -epsilon);
        ray.org_x[lane] = o.x, ray.org_y[lane] = o.y, ray.org_z[lane] = o.z;
        ray.dir_x[lane] = d.x, ray.dir_y[lane] = d.y, ray.dir_z[lane] = d.z;
        ray.tfar[lane] = tfar;
    }
}

}  // namespace

FillLighting makeFillLighting(const Scene& scene, const glm::mat4& view, float epsilon, bool sceneShadows, bool instances) {
    FillLighting out;
    out.bandThreshold = scene.toon.bandThreshold;
    out.epsilon = epsilon;
    out.instances = instances;
    for (const FillLight& l : scene.fillLights) {
        FillLightSetup setup;
        setup.view = fillLightInView(l, view);
        setup.positionWorld = l.position;
        setup.towardsWorld = -glm::normalize(l.direction);
        setup.shadows = l.castsShadows(sceneShadows);
        out.lights.push_back(setup);
    }
    return out;
}

std::size_t addFillLights(const FillLighting& fills, RTCScene scene, const PacketSurface& s, const int* hit, const RTCHit16& hits,
                          PacketColor& color, int* fillShadowed) {
    std::size_t rays = 0;
    for (const FillLightSetup& light : fills.lights) {
        alignas(64) float weight[kShadeLanes];
        alignas(64) int need[kShadeLanes];
        int active = 0;
        for (int lane = 0; lane < kShadeLanes; ++lane) {
            const bool on = hit[lane] && !s.silhouette[lane];
            const glm::vec3 n(s.normalX[lane], s.normalY[lane], s.normalZ[lane]);
            const glm::vec3 p(s.viewX[lane], s.viewY[lane], s.viewZ[lane]);
            weight[lane] = on ? fillLightWeight(light.view, n, p, fills.bandThreshold) : 0.0f;
            need[lane] = light.shadows && weight[lane] > 0.0f ? -1 : 0;
            active += need[lane] != 0;
        }
        if (active > 0) {
            alignas(64) RTCRay16 ray;
            setupRays(light, fills.epsilon, s, hits, need, ray);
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
        for (int lane = 0; lane < kShadeLanes; ++lane) {
            if (!(weight[lane] > 0.0f)) continue;
            const glm::vec3 diffuse(s.diffuseR[lane], s.diffuseG[lane], s.diffuseB[lane]);
            const glm::vec3 term = fillLightTerm(light.view, diffuse, weight[lane]);
            color.r[lane] += term.r;
            color.g[lane] += term.g;
            color.b[lane] += term.b;
        }
    }
    return rays;
}

}  // namespace celray
