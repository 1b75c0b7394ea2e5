#pragma once
// Private to tracer/embree: the stroke candidates of each object's mesh for one camera, before
// visibility. A mesh's edges are found once from its topology welded by position (split normals,
// UVs or materials leave one edge between two triangles), then each object classifies them for the
// camera: contour where its two faces turn opposite ways to the eye, border where no triangle lies
// across, material where the slots differ, crease where the shading normal is discontinuous and the
// faces meet at more than the style's creaseAngle (the raster creases' default rule). The edges of
// one kind are chained through the welded vertices they share (a vertex where exactly two meet), so
// a stroke follows the mesh as far as the kind does.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/scene.hpp>
#include <celray/strokes.hpp>
#include "tracer/embree/bvh/embree_impl.hpp"

namespace celray {

// One chain of edges of one kind on one object, in world space; `closed`: the last point joins the first.
struct EdgeChain {
    StrokeKind kind = StrokeKind::Contour;
    std::uint32_t object = 0;
    std::vector<glm::dvec3> points;
    bool closed = false;
};

// Where the eye looks from, in world space: a point for a perspective camera, a direction for a
// parallel one (explicit orthographic matrices).
struct CameraFacing {
    bool perspective = true;
    glm::dvec3 eye{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
    static CameraFacing of(const Camera& camera, int width, int height);
    // Whether a face with this (unnormalised) normal through `point` turns towards the eye.
    bool front(const glm::dvec3& normal, const glm::dvec3& point) const {
        return glm::dot(normal, perspective ? point - eye : direction) < 0.0;
    }
};

// The kinds an object's style draws, as a bit mask over StrokeKind (bit = 1 << kind); 0 when off.
unsigned strokeKindsDrawn(const LineStyle& style);

// Every object's chains in a fixed order (object, kind, then the lowest edge of the chain); the
// edge count, before chaining, adds to `edges`.
// `traced` keeps each mesh's welded adjacency (built on first use, shared with the line pass).
std::vector<EdgeChain> meshEdgeChains(const Scene& scene, const TraceScene::Impl& traced, const CameraFacing& facing,
                                      std::size_t& edges);

}  // namespace celray
