#include "tracer/embree/bvh/hit_object.hpp"

#include <cstring>

namespace celray {

namespace {
void toWorld(const glm::mat3& m, float& x, float& y, float& z) {
    const glm::vec3 n = m * glm::vec3(x, y, z);
    x = n.x, y = n.y, z = n.z;
}
}  // namespace

void resolvePacketHits(const InstanceTable& instances, const int* valid, RTCHit16& hit, unsigned* objects) {
    if (!instances.any) {
        std::memcpy(objects, hit.geomID, sizeof hit.geomID);
        return;
    }
    for (int lane = 0; lane < 16; ++lane) {
        const unsigned object = valid[lane] && hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID ? hitObject(hit, lane)
                                                                                           : RTC_INVALID_GEOMETRY_ID;
        objects[lane] = object;
        if (object != RTC_INVALID_GEOMETRY_ID && hit.instID[0][lane] != RTC_INVALID_GEOMETRY_ID)
            toWorld(instances.normalToWorld[object], hit.Ng_x[lane], hit.Ng_y[lane], hit.Ng_z[lane]);
    }
}

unsigned resolveHit(const InstanceTable& instances, RTCHit& hit) {
    if (hit.geomID == RTC_INVALID_GEOMETRY_ID) return RTC_INVALID_GEOMETRY_ID;
    const unsigned object = hitObject(hit);
    if (hit.instID[0] != RTC_INVALID_GEOMETRY_ID) toWorld(instances.normalToWorld[object], hit.Ng_x, hit.Ng_y, hit.Ng_z);
    return object;
}

void occludedByLane(RTCScene scene, const int* need, RTCRay16& ray) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (int lane = 0; lane < 16; ++lane) {
        if (!need[lane]) continue;
        RTCRay one{};
        one.org_x = ray.org_x[lane], one.org_y = ray.org_y[lane], one.org_z = ray.org_z[lane];
        one.dir_x = ray.dir_x[lane], one.dir_y = ray.dir_y[lane], one.dir_z = ray.dir_z[lane];
        one.tnear = ray.tnear[lane];
        one.tfar = ray.tfar[lane];
        one.time = ray.time[lane];
        one.mask = ray.mask[lane];
        one.id = ray.id[lane];
        rtcOccluded1(scene, &context, &one);
        ray.tfar[lane] = one.tfar;
    }
}

}  // namespace celray
