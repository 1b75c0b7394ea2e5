#include "tracer/embree/lines/reflected_lines.hpp"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/kernel/secondary_rays.hpp"
#include "tracer/embree/lines/line_coverage.hpp"
#include "toon/base/fresh_memory.hpp"
#include "tracer/embree/lines/oct_normal.hpp"

namespace celray {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// One ray of a path and what it met.
struct PathHit {
    bool hit = false;
    unsigned object = kNoHit;
    RTCRayHit rh{};
};

// The barycentrics (Embree's u, v) of point p on triangle (a, b, c).
glm::dvec2 barycentrics(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& p) {
    const glm::dvec3 e1 = b - a, e2 = c - a, r = p - a;
    const double d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
    const double d20 = glm::dot(r, e1), d21 = glm::dot(r, e2);
    const double denominator = d00 * d11 - d01 * d01;
    if (!(std::fabs(denominator) > 0.0)) return glm::dvec2(1.0 / 3.0);
    return glm::dvec2((d11 * d20 - d01 * d21) / denominator, (d00 * d21 - d01 * d20) / denominator);
}

PathHit intersect(RTCScene scene, const InstanceTable& instances, std::size_t objectCount, const glm::vec3& origin, const glm::vec3& direction,
                  float tnear, float tfar) {
    PathHit out;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit& rh = out.rh;
    rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
    rh.ray.tnear = tnear;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
    out.object = resolveHit(instances, rh.hit);  // an instance's object; Ng to world space
    out.hit = out.object < objectCount;
    return out;
}

float mean(const glm::vec3& v) { return (v.x + v.y + v.z) / 3.0f; }

}  // namespace

LinePaths::LinePaths(const Scene& scene, const TraceScene::Impl& traced, const LineFeatures& features)
    : scene_(scene), traced_(traced), features_(features) {
    bool anyTraced = false;
    for (const SceneObject& object : scene.objects) {
        ObjectData data;
        data.mesh = object.mesh.get();
        // The world-space shading normal, as the renderer's view-space one turned back.
        data.normalMatrix = glm::transpose(glm::inverse(glm::dmat3(glm::mat3(object.model))));
        objects_.push_back(data);
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) anyTraced |= object.surfaceMaterial(slot).traced();
    }
    bool drawn = false;
    for (std::uint32_t id = 0; id < features.styleCount(); ++id) {
        const LineStyle& style = features.style(id);
        drawn |= style.enabled && style.inReflections;
    }
    any_ = anyTraced && drawn && scene.maxDepth > 0;
    epsilon_ = 2.0f * traced.scale * 2e-5f;  // the bounce rays' offset (tile_kernel.cpp, makeSecondarySetup)
}

bool LinePaths::traced(const LineHit& hit) const {
    if (hit.object == kNoHit || hit.object >= scene_.objects.size()) return false;
    return scene_.objects[hit.object].surfaceMaterial(features_.material(hit.object, hit.primitive)).traced();
}

LineHit LinePaths::follow(double px, double py, LinePath& path, const LineHit* primary, std::size_t* rays) const {
    path = LinePath{};
    std::size_t traced = 0;
    struct Count {  // the rays this path traced, handed out however it returns
        std::size_t* to;
        const std::size_t& n;
        ~Count() {
            if (to) *to += n;
        }
    } count{rays, traced};
    const PrimaryRay camera = features_.camera().ray(px, features_.imageHeight() - py);
    PathHit at;
    if (primary) {
        // The primary grid's hit, as the ray met it: its barycentrics from the point on the
        // triangle, no second ray.
        at.hit = primary->object != kNoHit && primary->object < scene_.objects.size();
        at.object = primary->object;
        if (at.hit) {
            const TriangleMesh& mesh = *objects_[at.object].mesh;
            const glm::dmat4 model(scene_.objects[at.object].model);
            const glm::uvec3 tri = mesh.triangles[primary->primitive];
            glm::dvec3 corner[3];
            for (int k = 0; k < 3; ++k) corner[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[tri[k]]), 1.0));
            const glm::dvec3 p = glm::dvec3(camera.origin) + glm::dvec3(camera.direction) * double(primary->t);
            const glm::dvec2 uv = barycentrics(corner[0], corner[1], corner[2], p);
            const glm::vec3 ng(decodeOctNormal(primary->normal));
            at.rh.hit.primID = primary->primitive;
            at.rh.hit.u = float(uv.x), at.rh.hit.v = float(uv.y);
            at.rh.hit.Ng_x = ng.x, at.rh.hit.Ng_y = ng.y, at.rh.hit.Ng_z = ng.z;
            at.rh.ray.tfar = primary->t;
        }
    } else {
        at = intersect(traced_.scene, traced_.instances, scene_.objects.size(), camera.origin, camera.direction, camera.tnear, camera.tfar);
        ++traced;
    }
    glm::vec3 origin = camera.origin, direction = camera.direction;
    double travelled = 0.0;  // the path's length before the current ray, in world units
    std::uint64_t key = 0;
    float weight = 1.0f;
    for (int depth = 0;; ++depth) {
        if (!at.hit) {
            path.key = key, path.weight = weight;
            path.origin = origin, path.direction = glm::normalize(direction);
            return kNoLineHit;
        }
        const RTCHit& h = at.rh.hit;
        const std::uint32_t slot = features_.material(at.object, h.primID);
        const Material& material = scene_.objects[at.object].surfaceMaterial(slot);
        const float t = at.rh.ray.tfar;
        if (!material.traced() || depth >= scene_.maxDepth) {
            if (depth == 0) return kNoLineHit;  // no mirror or glass first: the primary grid's point
            // The end, seen from the virtual eye `travelled` behind the last ray's origin: the
            // sample's distance is the path's length.
            const glm::vec3 unit = glm::normalize(direction);
            const float scale = glm::length(direction);
            path.key = key, path.weight = weight;
            path.direction = unit;
            path.origin = origin - unit * float(travelled);
            LineHit end;
            end.object = at.object;
            end.primitive = h.primID;
            end.t = float(travelled + double(t) * double(scale));
            end.normal = encodeOctNormal(glm::vec3(h.Ng_x, h.Ng_y, h.Ng_z));
            return end;
        }
        // The bounce as secondary_rays.cpp makes it: the interpolated normal facing the ray.
        const glm::vec3 d = glm::normalize(direction);
        const glm::vec3 p = origin + direction * t;
        travelled += double(t) * double(glm::length(direction));
        const TriangleMesh& mesh = *objects_[at.object].mesh;
        const glm::uvec3 tri = mesh.triangles[h.primID];
        const glm::dvec3 interpolated = (1.0 - double(h.u) - double(h.v)) * glm::dvec3(mesh.normals[tri[0]]) +
                                        double(h.u) * glm::dvec3(mesh.normals[tri[1]]) + double(h.v) * glm::dvec3(mesh.normals[tri[2]]);
        glm::vec3 n = glm::vec3(glm::normalize(objects_[at.object].normalMatrix * interpolated));
        glm::vec3 ng = glm::normalize(glm::vec3(h.Ng_x, h.Ng_y, h.Ng_z));
        const bool inside = glm::dot(n, d) > 0.0f;
        if (inside) n = -n;
        if (glm::dot(ng, d) > 0.0f) ng = -ng;
        glm::vec3 next = d - 2.0f * glm::dot(d, n) * n, side = ng;
        bool refracted = false;
        if (material.glass.enabled) {
            glm::vec3 through(0.0f);
            const float fresnel = refractRay(d, n, inside ? material.glass.ior : 1.0f / material.glass.ior, through);
            if (fresnel < 1.0f) {
                next = through, side = -ng, refracted = true;
                weight *= (1.0f - fresnel) * mean(material.glass.tint);
            }
        } else {
            weight *= material.mirror * mean(material.mirrorTint);
        }
        // Which surface, which way: FNV-1a over the path's steps (never 0 once a step is in).
        const std::uint64_t step = (std::uint64_t(at.object) << 1) | (refracted ? 1u : 0u);
        key = ((key ^ step) * 1099511628211ull) | 1ull;
        origin = bounceOrigin(p, next, side, epsilon_);
        direction = next;
        at = intersect(traced_.scene, traced_.instances, scene_.objects.size(), origin, direction, 0.0f, kInf);
        ++traced;
    }
}

LineSample LinePaths::sample(const LineHit& hit, const LinePath& path) const {
    PrimaryRay ray;
    ray.origin = path.origin;
    ray.direction = path.direction;
    return features_.sampleAlong(hit, ray);
}

LineSample LinePaths::trace(double px, double py, std::uint64_t& key, std::size_t* rays) const {
    LinePath path;
    const LineHit end = follow(px, py, path, nullptr, rays);
    key = path.key;
    return sample(end, path);
}

void traceReflectedGrid(const LineGrid& primary, const LinePaths& paths, LineGrid& out, std::atomic<std::size_t>& rays,
                        const RenderOptions& options) {
    out.width = primary.width, out.height = primary.height, out.quality = primary.quality;
    const std::size_t points = std::size_t(out.width) * std::size_t(out.height);
    // Written whole by the loop below, which first touches the pages on every thread.
    allocateUnfilledPlane(out.ends, points);
    allocateUnfilledPlane(out.paths, points);
    tbb::parallel_for(tbb::blocked_range<int>(0, out.height, 4), [&](const tbb::blocked_range<int>& rows) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw LinesCancelled();
        std::size_t count = 0;
        for (int j = rows.begin(); j != rows.end(); ++j)
            for (int i = 0; i < out.width; ++i) {
                const std::size_t k = out.index(i, j);
                if (!paths.traced(primary.hits[k])) {  // most points: no ray at all
                    out.ends[k] = kNoLineHit;
                    out.paths[k] = LinePath{};
                    continue;
                }
                out.ends[k] = paths.follow(out.x(i), out.y(j), out.paths[k], &primary.hits[k], &count);
            }
        rays += count;
    });
    out.hits = out.ends.data();
}

}  // namespace celray
