#pragma once
// Private to tracer/embree: what the feature-line pass knows about one point of the image plane
// (the surface a ray through it sees) and which line, if any, lies between two such points.
//
// A point's surface is described by its triangle's geometric (face) normal and the exact point
// where the ray meets that triangle's plane, never by the interpolated vertex normals: a crease is
// where the faces turn, so split or smoothed normals neither move nor split it, and the boundary
// between two triangles found by bisection is their shared mesh edge.
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/lines.hpp>
#include <celray/scene.hpp>
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/embree_impl.hpp"
#include "tracer/embree/ray_camera.hpp"

namespace celray {

struct LineSample {
    std::uint32_t object = kNoHit;  // index into Scene::objects; kNoHit: background
    std::uint32_t primitive = kNoHit;
    std::uint32_t material = 0;     // the triangle's material slot
    glm::dvec3 position{0.0};       // world space, on the triangle's plane
    glm::dvec3 normal{0.0};         // unit face normal turned towards the eye
    double distance = 0.0;          // from the ray's origin
};

struct LineEvent {
    std::uint8_t kind = kLineNone;  // one LineKind bit
    std::uint32_t owner = kNoHit;   // the object whose style draws it
    explicit operator bool() const { return kind != kLineNone; }
};

class LineFeatures {
public:
    LineFeatures(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, int imageHeight);

    // The surface seen through image point (px, py): pixel units, origin at the image's top-left
    // corner, pixel centres at +0.5. Traces one ray.
    LineSample trace(double px, double py) const;
    // The same from a primary hit already traced through that point (the framebuffer's records).
    LineSample fromHit(std::uint32_t object, std::uint32_t primitive, double px, double py) const;

    // The line between two points' surfaces, as the style of its owner draws it (kLineNone when
    // there is none, or the owner's style does not draw that kind).
    LineEvent classify(const LineSample& a, const LineSample& b) const;

    const LineStyle& style(std::uint32_t object) const { return styles_[object]; }
    bool anyEnabled() const { return anyEnabled_; }
    float widest() const { return widest_; }  // the widest enabled line, pixels
    int quality() const { return quality_; }  // the finest grid any enabled style asks for

    // Whether the pair may hold a line that needs the points' surfaces (crease, depth, material
    // on one object, or an outline tie between two objects): the cheap test before fromHit.
    bool needsSurfaces(std::uint32_t objectA, std::uint32_t objectB) const;

private:
    void surface(LineSample& s, const PrimaryRay& ray) const;


    const Scene& scene_;
    RTCScene embree_;
    const RayCamera& camera_;
    double imageHeight_;
    std::vector<LineStyle> styles_;    // per object, resolved
    std::vector<float> cosCrease_;     // per object, cos(creaseAngle)
    std::vector<glm::dmat4> models_;   // per object, in double for the plane maths
    bool anyEnabled_ = false;
    float widest_ = 0.0f;
    int quality_ = 1;
};

// Whether any object of the scene draws feature lines.
bool sceneDrawsLines(const Scene& scene);

}  // namespace celray
