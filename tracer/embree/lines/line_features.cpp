#include "tracer/embree/lines/line_features.hpp"

#include <algorithm>
#include <cmath>

#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/lines/oct_normal.hpp"

namespace celray {

namespace {

// Whether some slot of the object has a line style of its own (then each slot gets an entry).
bool slotsDiffer(const SceneObject& object) {
    for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot)
        if (object.surfaceMaterial(slot).lines) return true;
    return false;
}

}  // namespace

bool sceneDrawsLines(const Scene& scene) {
    for (const SceneObject& object : scene.objects)
        for (std::uint32_t slot = 0; slot < object.styleSlots(); ++slot) {
            const LineStyle& style = scene.lineStyleOf(object, slot);
            if (style.enabled && style.kinds != kLineNone) return true;
        }
    return false;
}

LineFeatures::LineFeatures(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, int imageHeight)
    : scene_(scene), embree_(traced.scene), camera_(camera), imageHeight_(imageHeight), instances_(traced.instances) {
    eye_ = glm::dvec3(scene.camera.eye);
    for (std::uint32_t index = 0; index < scene.objects.size(); ++index) {
        const SceneObject& object = scene.objects[index];
        const std::uint32_t slots = slotsDiffer(object) ? object.styleSlots() : 1u;
        styleBase_.push_back(std::uint32_t(styles_.size()));
        styleSlots_.push_back(slots);
        std::uint8_t kinds = kLineNone;
        double depthThreshold = HUGE_VAL, cosCrease = -1.0;
        bool mixed = false;
        for (std::uint32_t slot = 0; slot < slots; ++slot) {
            LineStyle style = scene.lineStyleOf(object, slot);
            if (style.kinds == kLineNone) style.enabled = false;
            styles_.push_back(style);
            styleObject_.push_back(index);
            cosCrease_.push_back(float(std::cos(double(style.creaseAngle) * M_PI / 180.0)));
            depthThreshold = std::min(depthThreshold, double(style.depthThreshold));
            cosCrease = std::max(cosCrease, double(cosCrease_.back()));
            mixed |= style.priority != styles_[styleBase_.back()].priority;
            if (!style.enabled) continue;
            kinds = std::uint8_t(kinds | style.kinds);
            anyEnabled_ = true;
            widest_ = std::max(widest_, style.widest());
            anyStyledWidth_ |= style.reducesWithDepth() || style.taper > 0.0f;
            quality_ = std::max(quality_, style.quality);
        }
        objectKinds_.push_back(kinds);
        objectDepthThreshold_.push_back(depthThreshold);
        objectCosCrease_.push_back(cosCrease);
        objectPriority_.push_back(styles_[styleBase_.back()].priority);
        mixedPriority_.push_back(mixed ? 1 : 0);
        slots_.push_back(&object.mesh->materialSlots);
        anyMaterialSlots_ |= !object.mesh->materialSlots.empty();
        const bool needsTopology = (kinds & (kLineCrease | kLineContour)) && index < traced.meshes.size();
        adjacency_.push_back(needsTopology ? &traced.adjacency(*traced.meshes[index]) : nullptr);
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
