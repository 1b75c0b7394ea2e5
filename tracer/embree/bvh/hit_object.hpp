#pragma once
// Private to tracer/: which scene object an Embree hit belongs to. Objects are either baked into
// the top-level BVH as their own triangle geometry (geometry ID = object index) or instances of a
// per-mesh BVH (instance ID = object index, geometry ID = 0 inside the mesh's scene). Every place
// that maps a hit to an object goes through hitObject(), so it holds for both kinds.
#include <embree3/rtcore.h>

#include <vector>

#include <glm/glm.hpp>

namespace celray {

// The index into Scene::objects of the object a ray hit, or RTC_INVALID_GEOMETRY_ID for a miss.
// The hit's primID is the triangle's index in that object's mesh either way.
inline unsigned hitObject(unsigned geomID, unsigned instID) {
    return instID != RTC_INVALID_GEOMETRY_ID ? instID : geomID;
}
inline unsigned hitObject(const RTCHit& hit) { return hitObject(hit.geomID, hit.instID[0]); }
inline unsigned hitObject(const RTCHit16& hit, int lane) { return hitObject(hit.geomID[lane], hit.instID[0][lane]); }

// What turning instance hits into world-space hits needs, per object.
struct InstanceTable {
    bool any = false;  // no instance at all: hits need no fixing
    // For an instanced object, the cofactor matrix of its model's upper 3x3: Embree reports an
    // instance hit's geometric normal in the mesh's own space, and the cofactor maps it to the
    // normal Embree would report for the same triangle baked in world space (the cross product of
    // the transformed edges, mirror transforms included). Identity for baked objects.
    std::vector<glm::mat3> normalToWorld;
};

// After rtcIntersect16: objects[lane] = hitObject(hit, lane) for each lane (misses give
// RTC_INVALID_GEOMETRY_ID), and the geometric normal of instance hits turned to world space, so
// shading and shadow-ray offsets read the same kind of hit for either kind of object.
void resolvePacketHits(const InstanceTable& instances, const int* valid, RTCHit16& hit, unsigned* objects);

// The same for one ray; returns the object index.
unsigned resolveHit(const InstanceTable& instances, RTCHit& hit);

// rtcOccluded16 for a scene with instances, one rtcOccluded1 per lane in `need`: Embree 3.13.5's
// packet occlusion through instances never returned here (a 100-instance grid with shadow rays
// from its surfaces spun in rtcOccluded16 for minutes; rtcIntersect16 and rtcOccluded1 are fine).
// Occluded lanes get tfar = -inf, as rtcOccluded16 gives them.
void occludedByLane(RTCScene scene, const int* need, RTCRay16& ray);

}  // namespace celray
