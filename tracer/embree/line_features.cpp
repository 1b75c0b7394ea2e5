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
    for (const SceneObject& object : scene.objects) {
        models_.emplace_back(object.model);
        normalMatrices_.push_back(glm::transpose(glm::inverse(glm::dmat3(models_.back()))));
    }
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
    surface(s, ray, nullptr);
    return s;
}

LineSample LineFeatures::fromHit(std::uint32_t object, std::uint32_t primitive, double px, double py, PlaneCache* cache) const {
    LineSample s;
    if (object == kNoHit || object >= scene_.objects.size()) return s;
    s.object = object;
    s.primitive = primitive;
    surface(s, camera_.ray(px, imageHeight_ - py), cache);
    return s;
}

// The normal from the object-space corners through the normal matrix, and one corner moved to
// world space for the offset: a third of the transforms of moving all three corners.
TrianglePlane LineFeatures::plane(std::uint32_t object, std::uint32_t primitive) const {
    const TriangleMesh& mesh = *scene_.objects[object].mesh;
    const glm::uvec3 t = mesh.triangles[primitive];
    const glm::dvec3 p0(mesh.positions[t.x]), p1(mesh.positions[t.y]), p2(mesh.positions[t.z]);
    const glm::dvec3 n = normalMatrices_[object] * glm::cross(p1 - p0, p2 - p0);
    const double length = glm::length(n);
    if (!(length > 0.0)) return {};
    const glm::dvec3 v0(models_[object] * glm::dvec4(p0, 1.0));
    return {n / length, glm::dot(n / length, v0)};
}

// The ray meets the triangle's plane; in double, so the plane offsets the depth test compares stay
// well above rounding even for a ground plane seen at a grazing angle. Planes come from the
// triangle's corners (a table of every triangle's plane would be megabytes of fresh pages per
// render for a large mesh), through the worker's cache.
void LineFeatures::surface(LineSample& s, const PrimaryRay& ray, PlaneCache* cache) const {
    TrianglePlane p;
    if (const TrianglePlane* known = cache ? cache->find(s.object, s.primitive) : nullptr) {
        p = *known;
    } else {
        p = plane(s.object, s.primitive);
        if (cache) cache->put(s.object, s.primitive, p);
    }
    const glm::dvec3 origin(ray.origin), direction(ray.direction);
    glm::dvec3 n = p.normal;
    double offset = p.offset;
    if (n == glm::dvec3(0.0)) n = -glm::normalize(direction), offset = glm::dot(n, origin);  // no plane: at the near point
    if (glm::dot(n, direction) > 0.0) n = -n, offset = -offset;  // towards the eye, whatever the winding
    const double along = glm::dot(direction, n);
    const double tHit = along != 0.0 ? (offset - glm::dot(origin, n)) / along : 0.0;
    s.position = origin + direction * tHit;
    s.normal = n;
    const glm::dvec3 fromOrigin = s.position - origin;
    s.distanceSquared = std::max(glm::dot(fromOrigin, fromOrigin), 1e-300);
    const TriangleMesh& mesh = *scene_.objects[s.object].mesh;
    if (s.primitive < mesh.materialSlots.size()) s.material = mesh.materialSlots[s.primitive];
}


}  // namespace celray
