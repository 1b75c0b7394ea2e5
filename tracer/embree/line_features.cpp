#include "tracer/embree/line_features.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/embree/hit_object.hpp"

namespace celray {

namespace {

const LineStyle& resolvedStyle(const Scene& scene, const SceneObject& object) { return object.lines ? *object.lines : scene.lines; }

}  // namespace

bool sceneDrawsLines(const Scene& scene) {
    for (const SceneObject& object : scene.objects)
        if (resolvedStyle(scene, object).enabled && resolvedStyle(scene, object).kinds != kLineNone) return true;
    return false;
}

LineFeatures::LineFeatures(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, int imageHeight)
    : scene_(scene), embree_(traced.scene), camera_(camera), imageHeight_(imageHeight) {
    for (const SceneObject& object : scene.objects) {
        LineStyle style = resolvedStyle(scene, object);
        if (style.kinds == kLineNone) style.enabled = false;
        styles_.push_back(style);
        cosCrease_.push_back(float(std::cos(double(style.creaseAngle) * M_PI / 180.0)));
        if (!style.enabled) continue;
        anyEnabled_ = true;
        widest_ = std::max(widest_, style.width);
        quality_ = std::max(quality_, style.quality);
    }
    for (const SceneObject& object : scene.objects) models_.emplace_back(object.model);
}

bool LineFeatures::needsSurfaces(std::uint32_t a, std::uint32_t b) const {
    if (a == kNoHit || b == kNoHit) return false;
    if (a != b) return styles_[a].priority == styles_[b].priority;  // the nearer one draws
    return styles_[a].enabled && (styles_[a].kinds & (kLineCrease | kLineDepth | kLineMaterial));
}

LineSample LineFeatures::trace(double px, double py) const {
    const PrimaryRay ray = camera_.ray(px, imageHeight_ - py);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = ray.origin.x, rh.ray.org_y = ray.origin.y, rh.ray.org_z = ray.origin.z;
    rh.ray.dir_x = ray.direction.x, rh.ray.dir_y = ray.direction.y, rh.ray.dir_z = ray.direction.z;
    rh.ray.tnear = ray.tnear;
    rh.ray.tfar = ray.tfar;  // the far plane, as the primary rays (-inf: no ray there, a miss)
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(embree_, &context, &rh);
    LineSample s;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return s;
    s.object = hitObject(rh.hit);  // an instance's object, not its mesh's geometry
    if (s.object >= scene_.objects.size()) return LineSample{};
    s.primitive = rh.hit.primID;
    surface(s, ray);
    return s;
}

LineSample LineFeatures::fromHit(std::uint32_t object, std::uint32_t primitive, double px, double py) const {
    LineSample s;
    if (object == kNoHit || object >= scene_.objects.size()) return s;
    s.object = object;
    s.primitive = primitive;
    surface(s, camera_.ray(px, imageHeight_ - py));
    return s;
}

// The ray meets the triangle's plane; in double, so the plane offsets the depth test compares stay
// well above rounding even for a ground plane seen at a grazing angle.
void LineFeatures::surface(LineSample& s, const PrimaryRay& ray) const {
    // The triangle's plane from its corners, per point rather than tabled per triangle: a table
    // for a million-triangle mesh is megabytes of fresh pages each render, dearer than the maths.
    const TriangleMesh& mesh = *scene_.objects[s.object].mesh;
    const glm::uvec3 t = mesh.triangles[s.primitive];
    const glm::dmat4& model = models_[s.object];
    const glm::dvec3 v0(model * glm::dvec4(glm::dvec3(mesh.positions[t.x]), 1.0));
    const glm::dvec3 v1(model * glm::dvec4(glm::dvec3(mesh.positions[t.y]), 1.0));
    const glm::dvec3 v2(model * glm::dvec4(glm::dvec3(mesh.positions[t.z]), 1.0));
    const glm::dvec3 origin(ray.origin), direction(ray.direction);
    glm::dvec3 n = glm::cross(v1 - v0, v2 - v0);
    const double length = glm::length(n);
    n = length > 0.0 ? n / length : -glm::normalize(direction);
    if (glm::dot(n, direction) > 0.0) n = -n;  // towards the eye, whatever the winding
    const double offset = length > 0.0 ? glm::dot(n, v0) : glm::dot(n, origin);  // no plane: at the near point
    const double along = glm::dot(direction, n);
    const double tHit = along != 0.0 ? (offset - glm::dot(origin, n)) / along : 0.0;
    s.position = origin + direction * tHit;
    s.normal = n;
    s.distance = std::max(glm::length(s.position - origin), 1e-300);
    if (s.primitive < mesh.materialSlots.size()) s.material = mesh.materialSlots[s.primitive];
}

LineEvent LineFeatures::classify(const LineSample& a, const LineSample& b) const {
    LineEvent e;
    if (a.object == kNoHit && b.object == kNoHit) return e;
    if (a.object != b.object) {
        e.kind = kLineOutline;
        if (a.object == kNoHit || b.object == kNoHit) {
            e.owner = a.object == kNoHit ? b.object : a.object;
        } else {
            // On an edge two objects share, the higher priority draws it; then the nearer one.
            const int pa = styles_[a.object].priority, pb = styles_[b.object].priority;
            if (pa != pb)
                e.owner = pa > pb ? a.object : b.object;
            else if (a.distance != b.distance)
                e.owner = a.distance < b.distance ? a.object : b.object;
            else
                e.owner = std::min(a.object, b.object);
        }
    } else if (a.primitive != b.primitive) {
        e.owner = a.object;
        const LineStyle& style = styles_[a.object];
        // Depth: either point lies off the other's plane by more than the threshold, relative to
        // its distance from the eye. Symmetric, so both sides of the jump see the same line.
        const double offA = std::fabs(glm::dot(b.position - a.position, a.normal));
        const double offB = std::fabs(glm::dot(a.position - b.position, b.normal));
        const double near = std::min(a.distance, b.distance);
        if (std::max(offA, offB) > double(style.depthThreshold) * near)
            e.kind = kLineDepth;
        else if (a.material != b.material)
            e.kind = kLineMaterial;
        else if (glm::dot(a.normal, b.normal) < double(cosCrease_[a.object]))
            e.kind = kLineCrease;
    }
    if (e.kind == kLineNone) return e;
    const LineStyle& style = styles_[e.owner];
    if (!style.enabled || !(style.kinds & e.kind)) return {};
    return e;
}

}  // namespace celray
