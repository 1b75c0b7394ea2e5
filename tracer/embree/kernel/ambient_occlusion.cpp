#include "tracer/embree/kernel/ambient_occlusion.hpp"

#include <cmath>
#include <limits>

#include <celray/scene.hpp>
#include "tracer/embree/bvh/hit_object.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// A cosine-weighted spiral: ray k of n at height sqrt(1 - u), u = (k + 1/2) / n (equal solid
// shares of the projected disc), turned by the golden angle so no two rays line up.
std::vector<glm::vec3> hemisphereSpiral(int n) {
    std::vector<glm::vec3> out;
    const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
        const double u = (k + 0.5) / n;
        const double r = std::sqrt(u), phi = golden * k;
        out.emplace_back(float(r * std::cos(phi)), float(r * std::sin(phi)), float(std::sqrt(1.0 - u)));
    }
    return out;
}

// An orthonormal frame around the unit n without a branch on its direction's size (the frame of
// Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
void frameAround(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

}  // namespace

OcclusionSetup makeOcclusionSetup(const Scene& scene, const glm::mat3& viewToWorld, float epsilon, bool instances) {
    OcclusionSetup setup;
    if (!scene.toon.model || !scene.toon.model->ao.enabled) return setup;
    setup.enabled = true;
    setup.ao = scene.toon.model->ao;
    setup.viewToWorld = viewToWorld;
    // A faceted curved mesh shaded with smooth normals sees its own neighbouring facets from just
    // above the hit point: the rays start a hundredth of the distance out.
    setup.start = std::fmax(epsilon, setup.ao.distance * 0.01f);
    setup.directions = hemisphereSpiral(setup.ao.samples);
    setup.instances = instances;
    return setup;
}

std::size_t applyOcclusion(const OcclusionSetup& setup, RTCScene scene, const PacketSurface& s, const int* hit,
                           PacketColor& color, int* occluded, const RTCRay16* along) {
    alignas(64) int on[kShadeLanes];
    glm::vec3 normal[kShadeLanes], tangent[kShadeLanes], bitangent[kShadeLanes];
    int active = 0;
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        on[lane] = hit[lane] && !s.silhouette[lane] ? -1 : 0;
        if (!on[lane]) continue;
        ++active;
        glm::vec3 n(s.normalX[lane], s.normalY[lane], s.normalZ[lane]);
        // The camera is at the view space origin: a normal pointing away from it is the far side's.
        if (!along && n.x * s.viewX[lane] + n.y * s.viewY[lane] + n.z * s.viewZ[lane] > 0.0f) n = -n;
        normal[lane] = glm::normalize(setup.viewToWorld * n);
        if (along && glm::dot(normal[lane], glm::vec3(along->dir_x[lane], along->dir_y[lane], along->dir_z[lane])) > 0.0f)
            normal[lane] = -normal[lane];
        frameAround(normal[lane], tangent[lane], bitangent[lane]);
    }
    if (active == 0) return 0;
    int blocked[kShadeLanes] = {};
    for (const glm::vec3& d : setup.directions) {
        alignas(64) RTCRay16 ray;
        alignas(64) int need[kShadeLanes];
        for (int lane = 0; lane < kShadeLanes; ++lane) {
            need[lane] = on[lane];
            const glm::vec3 w = on[lane] ? tangent[lane] * d.x + bitangent[lane] * d.y + normal[lane] * d.z : glm::vec3(0.0f, 0.0f, 1.0f);
            ray.org_x[lane] = s.worldX[lane];
            ray.org_y[lane] = s.worldY[lane];
            ray.org_z[lane] = s.worldZ[lane];
            ray.dir_x[lane] = w.x;
            ray.dir_y[lane] = w.y;
            ray.dir_z[lane] = w.z;
            ray.tnear[lane] = setup.start;
            ray.tfar[lane] = setup.ao.distance;
            ray.time[lane] = 0.0f;
            ray.mask[lane] = 0xffffffffu;
            ray.id[lane] = unsigned(lane);
            ray.flags[lane] = 0;
        }
        if (setup.instances) {
            occludedByLane(scene, need, ray);
        } else {
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            rtcOccluded16(need, scene, &context, &ray);
        }
        for (int lane = 0; lane < kShadeLanes; ++lane) blocked[lane] += on[lane] && ray.tfar[lane] == -kInf;
    }
    const float n = float(setup.directions.size());
    for (int lane = 0; lane < kShadeLanes; ++lane) {
        if (!on[lane] || blocked[lane] == 0) continue;
        const glm::vec3 c(color.r[lane], color.g[lane], color.b[lane]);
        const glm::vec3 dark = occludedColor(setup.ao, c, float(blocked[lane]) / n);
        occluded[lane] = dark != c;
        color.r[lane] = dark.r;
        color.g[lane] = dark.g;
        color.b[lane] = dark.b;
    }
    return std::size_t(active) * setup.directions.size();
}

}  // namespace celray
