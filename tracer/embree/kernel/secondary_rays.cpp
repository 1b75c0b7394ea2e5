#include "tracer/embree/kernel/secondary_rays.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <celray/scene.hpp>
#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/kernel/shade_hits.hpp"
#include "tracer/embree/kernel/tile_kernel.hpp"

namespace celray {

namespace {

constexpr int N = kShadeLanes;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kSmallestWeight = 1.0f / 1024.0f;

// One bounce's packet: lane i carries a ray of pixel lane i of the primary packet, or none.
struct Bounce {
    alignas(64) RTCRayHit16 rh;
    alignas(64) int on[N];
    float weight[3][N];
    LaneRays right, up;  // the neighbouring rays, only in scenes with textures
    int any = 0;
};

// What the lanes' paths add up to, per channel.
struct LaneSums {
    float rgb[3][N];
};

void clearBounce(Bounce& b) {
    b.any = 0;
    for (int lane = 0; lane < N; ++lane) {
        b.on[lane] = 0;
        RTCRay16& r = b.rh.ray;
        r.org_x[lane] = r.org_y[lane] = r.org_z[lane] = 0.0f;
        r.dir_x[lane] = r.dir_y[lane] = 0.0f;
        r.dir_z[lane] = 1.0f;
        r.tnear[lane] = 0.0f;
        r.tfar[lane] = -kInf;
        r.time[lane] = 0.0f;
        r.mask[lane] = 0xffffffffu;
        r.id[lane] = unsigned(lane);
        r.flags[lane] = 0;
        b.rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
        b.rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
        b.rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
        for (int k = 0; k < 3; ++k) b.weight[k][lane] = 0.0f;
    }
}

void addRay(Bounce& b, int lane, const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& weight) {
    if (std::max(weight.x, std::max(weight.y, weight.z)) < kSmallestWeight) return;
    RTCRay16& r = b.rh.ray;
    r.org_x[lane] = origin.x;
    r.org_y[lane] = origin.y;
    r.org_z[lane] = origin.z;
    r.dir_x[lane] = direction.x;
    r.dir_y[lane] = direction.y;
    r.dir_z[lane] = direction.z;
    r.tfar[lane] = kInf;
    b.on[lane] = -1;
    for (int k = 0; k < 3; ++k) b.weight[k][lane] = weight[k];
    b.any = 1;
}

void followBounce(const ShadingContext& c, Bounce& b, int depth, LaneSums& out, std::size_t& rays, TileCounters& counters);

// A neighbouring ray past a bounce at p: it meets the tangent plane (p, ng), and leaves it as the
// lane's own ray does, mirrored about the shading normal n or refracted with eta (mirrored when
// it alone would be totally reflected). The planar approximation of Igehy's ray differentials:
// exact for a flat mirror or a flat pane.
void turnNeighbour(const LaneRays& in, int lane, const glm::vec3& p, const glm::vec3& n, const glm::vec3& ng, float offset,
                   bool refract, float eta, LaneRays& out) {
    const glm::vec3 o = in.origin(lane), d = glm::normalize(in.direction(lane));
    const float along = glm::dot(d, ng);
    const float t = std::fabs(along) > 1e-12f ? glm::dot(p - o, ng) / along : 0.0f;
    const glm::vec3 at = std::isfinite(t) ? o + t * d : p;
    glm::vec3 through = d - 2.0f * glm::dot(d, n) * n;
    if (refract) {
        glm::vec3 bent(0.0f);
        if (refractRay(d, n, eta, bent) < 1.0f) through = bent;
    }
    out.set(lane, at + ng * offset, through);
}

// For each lane of `keep` (hit lanes the caller hands on): the toon colour's kept share times the
// lane's weight into `out`, and the bounce rays its material sends, followed depth first. `depth`
// is the number of bounces behind these hits.
void spawn(const ShadingContext& c, const BounceInput& in, const int* keep, const PacketColor& color, const float (*weight)[N], int depth,
           LaneSums& out, float* reflected, std::size_t& rays, TileCounters& counters) {
    const SecondarySetup& setup = c.secondary;
    Bounce reflection, refraction;
    clearBounce(reflection);
    clearBounce(refraction);
    for (int lane = 0; lane < N; ++lane) {
        if (!keep[lane]) continue;
        const glm::vec3 w(weight[0][lane], weight[1][lane], weight[2][lane]);
        const glm::vec3 toon(color.r[lane], color.g[lane], color.b[lane]);
        const Material& material = triangleMaterial(c.objects[in.hits.object[lane]], in.hits.primitive[lane]);
        // The N.V line stays drawn over a mirror or a glass, as the line pass's lines do.
        if (!material.traced() || depth >= setup.maxDepth || in.surface.silhouette[lane]) {
            for (int k = 0; k < 3; ++k) out.rgb[k][lane] += w[k] * toon[k];
            continue;
        }
        const PacketSurface& s = in.surface;
        const glm::vec3 d = glm::normalize(glm::vec3(in.rays.ray.dir_x[lane], in.rays.ray.dir_y[lane], in.rays.ray.dir_z[lane]));
        glm::vec3 n = glm::normalize(setup.viewTransposed * glm::vec3(s.normalX[lane], s.normalY[lane], s.normalZ[lane]));
        glm::vec3 ng(in.rays.hit.Ng_x[lane], in.rays.hit.Ng_y[lane], in.rays.hit.Ng_z[lane]);
        ng = glm::normalize(ng);
        const bool inside = glm::dot(n, d) > 0.0f;  // the shading normal points out of a closed surface
        if (inside) n = -n;
        if (glm::dot(ng, d) > 0.0f) ng = -ng;  // towards the side the ray came from
        const glm::vec3 p(s.worldX[lane], s.worldY[lane], s.worldZ[lane]);
        const glm::vec3 mirrored = d - 2.0f * glm::dot(d, n) * n;
        const auto leave = [&](const glm::vec3& direction, const glm::vec3& side) { return bounceOrigin(p, direction, side, setup.epsilon); };
        if (material.glass.enabled) {
            glm::vec3 through(0.0f);
            const float eta = inside ? material.glass.ior : 1.0f / material.glass.ior;
            const float fresnel = refractRay(d, n, eta, through);
            addRay(reflection, lane, leave(mirrored, ng), mirrored, w * fresnel);
            if (fresnel < 1.0f) addRay(refraction, lane, leave(through, -ng), through, w * (1.0f - fresnel) * material.glass.tint);
            if (reflected) reflected[lane] = 1.0f;
            if (in.right && in.up) {
                for (const auto& [from, to] : {std::pair{in.right, &reflection.right}, std::pair{in.up, &reflection.up}})
                    turnNeighbour(*from, lane, p, n, ng, setup.epsilon, false, eta, *to);
                for (const auto& [from, to] : {std::pair{in.right, &refraction.right}, std::pair{in.up, &refraction.up}})
                    turnNeighbour(*from, lane, p, n, -ng, setup.epsilon, true, eta, *to);
            }
        } else {
            const float m = material.mirror;
            for (int k = 0; k < 3; ++k) out.rgb[k][lane] += w[k] * ((1.0f - m) * toon[k]);
            addRay(reflection, lane, leave(mirrored, ng), mirrored, w * m * material.mirrorTint);
            if (reflected) reflected[lane] = m;
            if (in.right && in.up) {
                turnNeighbour(*in.right, lane, p, n, ng, setup.epsilon, false, 1.0f, reflection.right);
                turnNeighbour(*in.up, lane, p, n, ng, setup.epsilon, false, 1.0f, reflection.up);
            }
        }
    }
    if (reflection.any) followBounce(c, reflection, depth + 1, out, rays, counters);
    if (refraction.any) followBounce(c, refraction, depth + 1, out, rays, counters);
}

// Traces a bounce packet, shades what it meets in the toon model and hands the hits on.
void followBounce(const ShadingContext& c, Bounce& b, int depth, LaneSums& out, std::size_t& rays, TileCounters& counters) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);  // incoherent: bounce rays fan out after a curved surface
    rtcIntersect16(b.on, c.scene, &context, &b.rh);
    alignas(64) int hit[N];
    alignas(64) unsigned object[N];
    for (int lane = 0; lane < N; ++lane) rays += b.on[lane] != 0;
    const bool any = laneKernels().hitMask(b.on, b.rh.hit.geomID, hit) != 0;
    for (int lane = 0; lane < N; ++lane)
        if (b.on[lane] && !hit[lane])
            for (int k = 0; k < 3; ++k) out.rgb[k][lane] += b.weight[k][lane] * c.background[k];
    if (!any) return;
    resolvePacketHits(*c.instances, b.on, b.rh.hit, object);
    const RTCRayHit16& r = b.rh;
    PacketHits hits{r.ray.org_x, r.ray.org_y, r.ray.org_z, r.ray.dir_x, r.ray.dir_y, r.ray.dir_z, r.ray.tfar,
                    r.hit.u,     r.hit.v,     object,      r.hit.primID, hit,         true};
    PacketTriangles triangles;
    fetchTriangles(c.objects.data(), hits, triangles);
    // The primary packets' shading, each point seen along its ray (shade_hits.hpp).
    const bool neighbours = c.textures != nullptr;
    const SeenAlong along{&r.ray, neighbours ? &b.right : nullptr, neighbours ? &b.up : nullptr};
    PacketSurface surface;
    PacketColor color, lookColor;
    alignas(64) int shadowed[N], textured[N], occluded[N];
    alignas(64) float reflected[N];
    alignas(64) std::uint32_t look[N];
    shadeHits(c, hits, triangles, r, 0, 0, 0, 0, surface, color, shadowed, textured, occluded, reflected, look, lookColor, counters, &along);
    spawn(c, BounceInput{r, hits, surface, along.right, along.up}, hit, color, b.weight, depth, out, nullptr, rays, counters);
}

}  // namespace

SecondarySetup makeSecondarySetup(const Scene& scene, const glm::mat4& view, float epsilon) {
    SecondarySetup setup;
    bool traced = false;
    for (const SceneObject& object : scene.objects) {
        traced = traced || object.material.traced();
        for (const Material& m : object.materials) traced = traced || m.traced();
    }
    setup.enabled = traced && scene.maxDepth > 0;
    setup.maxDepth = scene.maxDepth;
    // Bounce rays leave curved glass at every angle; the shadow rays' offset, doubled, clears the
    // rounding of the hit point for any of them.
    setup.epsilon = 2.0f * epsilon;
    setup.viewTransposed = glm::transpose(glm::mat3(view));
    return setup;
}

float refractRay(const glm::vec3& d, const glm::vec3& n, float eta, glm::vec3& refracted) {
    const float cosIn = -glm::dot(d, n);
    const float k = 1.0f - eta * eta * (1.0f - cosIn * cosIn);
    if (k <= 0.0f) return 1.0f;  // total internal reflection
    const float cosOut = std::sqrt(k);
    refracted = glm::normalize(eta * d + (eta * cosIn - cosOut) * n);
    // Fresnel's equations with eta = n1 / n2, each divided through by n2.
    const float rs = (eta * cosIn - cosOut) / (eta * cosIn + cosOut);
    const float rp = (cosIn - eta * cosOut) / (cosIn + eta * cosOut);
    return std::min(1.0f, 0.5f * (rs * rs + rp * rp));
}

std::size_t applySecondary(const ShadingContext& c, const BounceInput& in, int bx, int by, int sx, int sy, PacketColor& color,
                           float* reflected, TileCounters& counters) {
    alignas(64) int traced[N];
    int any = 0;
    for (int lane = 0; lane < N; ++lane) {
        reflected[lane] = 0.0f;
        traced[lane] = 0;
        if (!in.hits.hit[lane] || in.surface.silhouette[lane]) continue;
        traced[lane] = triangleMaterial(c.objects[in.hits.object[lane]], in.hits.primitive[lane]).traced() ? -1 : 0;
        any |= traced[lane];
    }
    if (!any) return 0;
    float ones[3][N];
    LaneSums sums;
    for (int k = 0; k < 3; ++k)
        for (int lane = 0; lane < N; ++lane) {
            ones[k][lane] = 1.0f;
            sums.rgb[k][lane] = 0.0f;
        }
    std::size_t rays = 0;
    if (c.textures) {
        LaneRays right, up;
        c.textures->neighbourRays(bx, by, sx, sy, c.samples, right, up);
        spawn(c, BounceInput{in.rays, in.hits, in.surface, &right, &up}, traced, color, ones, 0, sums, reflected, rays, counters);
    } else {
        spawn(c, in, traced, color, ones, 0, sums, reflected, rays, counters);
    }
    for (int lane = 0; lane < N; ++lane) {
        if (!traced[lane]) continue;
        color.r[lane] = sums.rgb[0][lane];
        color.g[lane] = sums.rgb[1][lane];
        color.b[lane] = sums.rgb[2][lane];
    }
    counters.secondaryRays += rays;
    return rays;
}

}  // namespace celray
