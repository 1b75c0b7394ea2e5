#include "tracer/embree/lines/line_features.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/lines/oct_normal.hpp"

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
    : scene_(scene), embree_(traced.scene), camera_(camera), imageHeight_(imageHeight), instances_(traced.instances) {
    eye_ = glm::dvec3(scene.camera.eye);
    for (const SceneObject& object : scene.objects) {
        LineStyle style = resolvedStyle(scene, object);
        if (style.kinds == kLineNone) style.enabled = false;
        styles_.push_back(style);
        cosCrease_.push_back(float(std::cos(double(style.creaseAngle) * M_PI / 180.0)));
        slots_.push_back(&object.mesh->materialSlots);
        anyMaterialSlots_ |= !object.mesh->materialSlots.empty();
        const std::size_t index = styles_.size() - 1;
        const bool needsTopology = style.enabled && (style.kinds & (kLineCrease | kLineContour)) && index < traced.meshes.size();
        adjacency_.push_back(needsTopology ? &traced.adjacency(*traced.meshes[index]) : nullptr);
        if (!style.enabled) continue;
        anyEnabled_ = true;
        widest_ = std::max(widest_, style.widest());
        anyStyledWidth_ |= style.reducesWithDepth() || style.taper > 0.0f;
        quality_ = std::max(quality_, style.quality);
    }
}

LineHit LineFeatures::traceHit(double px, double py) const { return hitAlong(camera_.ray(px, imageHeight_ - py)); }

LineSample LineFeatures::trace(double px, double py) const {
    const PrimaryRay ray = camera_.ray(px, imageHeight_ - py);  // made once for the trace and the sample
    return sampleAlong(hitAlong(ray), ray);
}

LineHit LineFeatures::hitAlong(const PrimaryRay& ray) const {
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
    LineHit hit = kNoLineHit;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    const unsigned object = resolveHit(instances_, rh.hit);  // an instance's object; Ng to world space
    if (object >= scene_.objects.size()) return hit;
    hit.object = object;
    hit.primitive = rh.hit.primID;
    hit.t = rh.ray.tfar;
    hit.normal = encodeOctNormal(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    return hit;
}

// In double from the hit's float distance: the plane offsets the depth test compares stay well
// above rounding even for a ground plane seen at a grazing angle.
LineSample LineFeatures::fromHit(const LineHit& hit, double px, double py, const RayCamera::Row* row) const {
    if (hit.object == kNoHit || hit.object >= scene_.objects.size()) return LineSample();
    return sampleAlong(hit, row ? RayCamera::rayInRow(*row, px) : camera_.ray(px, imageHeight_ - py));
}

LineSample LineFeatures::sampleAlong(const LineHit& hit, const PrimaryRay& ray) const {
    LineSample s;
    if (hit.object == kNoHit || hit.object >= scene_.objects.size()) return s;
    s.object = hit.object;
    s.primitive = hit.primitive;
    const glm::dvec3 origin(ray.origin), direction(ray.direction);
    glm::dvec3 n = decodeOctNormal(hit.normal);
    if (glm::dot(n, direction) > 0.0) n = -n;  // towards the eye, whatever the winding
    s.position = origin + direction * double(hit.t);
    s.normal = n;
    const glm::dvec3 fromOrigin = s.position - origin;
    s.distanceSquared = std::max(glm::dot(fromOrigin, fromOrigin), 1e-300);
    s.material = material(s.object, s.primitive);
    return s;
}
}  // namespace celray
