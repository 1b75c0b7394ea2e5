#pragma once
// Private to tracer/embree: what the feature-line pass knows about one point of the image plane
// (the surface a ray through it sees) and which line, if any, lies between two such points.
//
// A point's surface is described by its triangle's geometric (face) normal and the point where the
// ray meets it, never by the interpolated vertex normals: a crease is where the faces turn, so
// smoothed normals never move it, and the boundary between two triangles found by bisection is
// their shared mesh edge. Whether it is drawn follows the shading: only where the shading normal
// breaks across that edge (a hard edge, split normals), unless the style's creaseOnSmooth.
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/lines.hpp>
#include <celray/scene.hpp>
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

struct LineSample {
    std::uint32_t object = kNoHit;  // index into Scene::objects; kNoHit: background
    std::uint32_t primitive = kNoHit;
    std::uint32_t material = 0;     // the triangle's material slot
    glm::dvec3 position{0.0};       // world space, on the triangle's plane
    glm::dvec3 normal{0.0};         // unit face normal turned towards the eye
    double distanceSquared = 0.0;   // from the ray's origin (squared: the tests only compare it)
};

struct LineEvent {
    std::uint8_t kind = kLineNone;  // one LineKind bit
    std::uint32_t owner = kNoHit;   // the style that draws it (LineFeatures::style): its surface's object and slot
    std::uint8_t side = 0;          // 0: the first point's surface owns it, 1: the second's
    explicit operator bool() const { return kind != kLineNone; }
};

class LineFeatures {
public:
    LineFeatures(const Scene& scene, const TraceScene::Impl& traced, const RayCamera& camera, int imageHeight);

    // The hit of the ray through image point (px, py): pixel units, origin at the image's top-left
    // corner, pixel centres at +0.5.
    LineHit traceHit(double px, double py) const;
    // The surface a hit through that point shows: where the ray meets it and its geometric normal,
    // from the hit alone (no fetch of the triangle).
    // `row`, when given, is the camera's rays along the point's row (RayCamera::row).
    LineSample fromHit(const LineHit& hit, double px, double py, const RayCamera::Row* row = nullptr) const;
    const RayCamera& camera() const { return camera_; }
    double imageHeight() const { return imageHeight_; }
    // fromHit(traceHit(px, py), px, py), the ray made once.
    LineSample trace(double px, double py) const;

    // The line between two points' surfaces, as the style of its owner draws it (kLineNone when
    // there is none, or the owner's style does not draw that kind).
    LineEvent classify(const LineSample& a, const LineSample& b) const;

    // The styles are resolved once per object and material slot (material over object over
    // scene) into one small table: a line's owner is an index into it, so the pass never looks a
    // style up by key. An object without material styles has one entry.
    const LineStyle& style(std::uint32_t id) const { return styles_[id]; }
    std::uint32_t styleCount() const { return std::uint32_t(styles_.size()); }
    std::uint32_t styleId(std::uint32_t object, std::uint32_t slot) const {
        return styleBase_[object] + (slot < styleSlots_[object] ? slot : 0u);
    }
    std::uint32_t styleId(const LineSample& s) const { return styleId(s.object, s.material); }
    std::uint32_t styleObject(std::uint32_t id) const { return styleObject_[id]; }
    std::uint32_t objectCount() const { return std::uint32_t(styleBase_.size()); }
    // Whether some enabled style of the object draws one of these kinds.
    bool objectDraws(std::uint32_t object, std::uint8_t kinds) const { return (objectKinds_[object] & kinds) != 0; }
    // The most demanding of the object's styles, for the quick test that must never rule out a
    // line one of them draws: the smallest depth threshold, the cosine of the smallest crease angle.
    double objectDepthThreshold(std::uint32_t object) const { return objectDepthThreshold_[object]; }
    bool anyEnabled() const { return anyEnabled_; }
    float widest() const { return widest_; }  // the widest enabled line, pixels
    // Some enabled style's width varies along its strokes (by depth, or a taper): the coverage
    // then chains the segments and gives each end its own width.
    bool anyStyledWidth() const { return anyStyledWidth_; }
    double eyeDistance(const LineSample& s) const { return glm::length(s.position - eye_); }
    int quality() const { return quality_; }  // the finest grid any enabled style asks for

    // The material slot fromHit gives a point on this triangle of this object.
    std::uint32_t material(std::uint32_t object, std::uint32_t primitive) const {
        const std::vector<std::uint32_t>& slots = *slots_[object];
        return primitive < slots.size() ? slots[primitive] : 0u;
    }
    bool anyMaterialSlots() const { return anyMaterialSlots_; }  // some object's mesh has slots
    // The welded adjacency of the object's mesh where its style draws contour or crease lines, else null.
    const TriangleAdjacency* adjacency(std::uint32_t object) const { return adjacency_[object]; }
    // Whether the shading normal is continuous from triangle ta to triangle tb of the object, so
    // that a crease between them is drawn only with creaseOnSmooth. Neighbours answer by their
    // shared edge; triangles further apart (a mesh finer than the grid) are smooth unless both
    // border a hard edge, so a flat-shaded mesh keeps every crease. Without an adjacency, never.
    bool shadedSmoothly(std::uint32_t object, std::uint32_t ta, std::uint32_t tb) const;
    // The cosine the quick test compares two faces' normals with (the largest of the object's styles').
    double creaseCosine(std::uint32_t object) const { return double(objectCosCrease_[object]); }

    // Whether the pair may hold a line that needs the points' surfaces (crease, depth, material
    // on one object, or an outline tie between two objects): the cheap test before fromHit.
    bool needsSurfaces(std::uint32_t objectA, std::uint32_t objectB) const;

    // The surface a hit along `ray` shows (hit.t in the ray's units).
    LineSample sampleAlong(const LineHit& hit, const PrimaryRay& ray) const;

private:
    LineHit hitAlong(const PrimaryRay& ray) const;

    const Scene& scene_;
    RTCScene embree_;
    const RayCamera& camera_;
    double imageHeight_;
    const InstanceTable& instances_;
    std::vector<LineStyle> styles_;    // per style id (styleId), resolved
    std::vector<float> cosCrease_;     // per style id, cos(creaseAngle)
    std::vector<std::uint32_t> styleObject_;  // per style id, its object
    std::vector<std::uint32_t> styleBase_, styleSlots_;  // per object: its first style id, how many slots have one
    std::vector<std::uint8_t> objectKinds_;  // per object: the kinds its enabled styles draw
    std::vector<double> objectDepthThreshold_, objectCosCrease_;
    std::vector<int> objectPriority_;        // per object: its styles' priority, when they share one
    std::vector<std::uint8_t> mixedPriority_;  // per object: its styles' priorities differ
    std::vector<const std::vector<std::uint32_t>*> slots_;  // per object, its mesh's material slots
    std::vector<const TriangleAdjacency*> adjacency_;       // per object, or null (adjacency())
    bool anyMaterialSlots_ = false;
    bool anyEnabled_ = false;
    bool anyStyledWidth_ = false;
    glm::dvec3 eye_{0.0};
    float widest_ = 0.0f;
    int quality_ = 1;
};

// Whether any object of the scene draws feature lines.
bool sceneDrawsLines(const Scene& scene);

// Inline: the pass asks these for every edge between two different triangles.
inline bool LineFeatures::needsSurfaces(std::uint32_t a, std::uint32_t b) const {
    if (a == kNoHit || b == kNoHit) return false;
    // The nearer one draws on a tie; which slot a point shows decides its priority when they differ.
    if (a != b) return mixedPriority_[a] || mixedPriority_[b] || objectPriority_[a] == objectPriority_[b];
    return objectDraws(a, kLineCrease | kLineDepth | kLineMaterial);
}

inline bool LineFeatures::shadedSmoothly(std::uint32_t object, std::uint32_t ta, std::uint32_t tb) const {
    const TriangleAdjacency* adjacency = adjacency_[object];
    if (!adjacency || ta >= adjacency->across.size() || tb >= adjacency->across.size()) return false;
    const std::array<std::uint32_t, 3>& sides = adjacency->across[ta];
    for (int k = 0; k < 3; ++k)
        if (sides[k] == tb) return (adjacency->smoothAcross[ta] >> k) & 1u;
    auto bordersHardEdge = [&](std::uint32_t t) {
        for (int k = 0; k < 3; ++k)
            if (adjacency->across[t][k] != kNoTriangle && !((adjacency->smoothAcross[t] >> k) & 1u)) return true;
        return false;
    };
    return !(bordersHardEdge(ta) && bordersHardEdge(tb));
}

// Between two surfaces of different styles the line is drawn by: the higher priority; then, for
// an outline or a depth line, the nearer surface (the one in front, whose edge the line is); for a
// material line, the lower slot (the same all along the boundary, whichever side is nearer).
inline LineEvent LineFeatures::classify(const LineSample& a, const LineSample& b) const {
    LineEvent e;
    if (a.object == kNoHit && b.object == kNoHit) return e;
    const std::uint32_t ia = a.object == kNoHit ? kNoHit : styleId(a), ib = b.object == kNoHit ? kNoHit : styleId(b);
    auto ownedBy = [&](int side) {
        e.side = std::uint8_t(side);
        e.owner = side == 0 ? ia : ib;
    };
    auto nearer = [&]() {
        const int pa = styles_[ia].priority, pb = styles_[ib].priority;
        if (pa != pb) return pa > pb ? 0 : 1;
        if (a.distanceSquared != b.distanceSquared) return a.distanceSquared < b.distanceSquared ? 0 : 1;
        return a.object != b.object ? (a.object < b.object ? 0 : 1) : (ia <= ib ? 0 : 1);
    };
    if (a.object != b.object) {
        e.kind = kLineOutline;
        if (a.object == kNoHit || b.object == kNoHit)
            ownedBy(a.object == kNoHit ? 1 : 0);
        else
            ownedBy(nearer());  // on an edge two objects share, the higher priority draws it; then the nearer one
    } else if (a.primitive != b.primitive) {
        // Depth: either point lies off the other's plane by more than the threshold, relative to
        // its distance from the eye. Symmetric, so both sides of the jump see the same line; the
        // threshold is the style's that would draw it.
        const int front = ia == ib ? 0 : nearer();
        const double offA = std::fabs(glm::dot(b.position - a.position, a.normal));
        const double offB = std::fabs(glm::dot(a.position - b.position, b.normal));
        const double off = std::max(offA, offB), threshold = double(styles_[front == 0 ? ia : ib].depthThreshold);
        if (off * off > threshold * threshold * std::min(a.distanceSquared, b.distanceSquared)) {
            e.kind = kLineDepth;
            ownedBy(front);
        } else if (a.material != b.material) {
            e.kind = kLineMaterial;
            const int pa = styles_[ia].priority, pb = styles_[ib].priority;
            ownedBy(ia == ib || pa == pb ? (ia == ib || a.material < b.material ? 0 : 1) : (pa > pb ? 0 : 1));
        } else if (glm::dot(a.normal, b.normal) < double(cosCrease_[ia]) &&
                   (styles_[ia].creaseOnSmooth || !shadedSmoothly(a.object, a.primitive, b.primitive))) {
            e.kind = kLineCrease;  // one slot on both sides: one style
            ownedBy(0);
        }
    }
    if (e.kind == kLineNone) return e;
    const LineStyle& style = styles_[e.owner];
    if (!style.enabled || !(style.kinds & e.kind)) return {};
    return e;
}

}  // namespace celray
