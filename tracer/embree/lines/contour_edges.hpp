#pragma once
// Private to tracer/embree: the contour kind of the feature-line pass. A contour is the visible
// boundary between surface that faces the eye and surface that faces away: at an object's outline,
// and inside it where the surface folds behind itself (a horn, a chin, a leg in front of the body),
// whether or not the surface behind the fold is far enough to make a depth jump. An open mesh's
// border (an edge with no triangle across, a non-manifold edge too) is such a boundary as well: the
// surface ends there and hides what lies behind it (a flap, a tuft, a shell's rim), as Freestyle's
// border edges do.
//
// The contour is taken on the mesh's edges (the faces on either side of a welded edge, adjacency
// from TriangleAdjacency, lie on the same side of it in the image: the surface turns back there),
// not on the zero set of the interpolated normals: the occlusion the rays see ends exactly at
// such an edge, so the line lies where the visible triangle changes, and it needs no visibility of
// its own beyond one ray. (The interpolated contour lies inside the front triangles, off the
// occlusion by up to a triangle, and would need its own visibility test; tracer/bench/README.md
// gives the steadiness measured.)
//
// Per render the contour edges of every object whose style draws contour are found and filed by
// 8-pixel tile. The candidates are the mesh's joined edges (toon/mesh/repair/joined_edges.hpp,
// kept with the traced mesh): patches whose faces all face the camera, or all face away, are
// skipped whole, then edges whose two faces face one way, and only the rest are projected. The pass asks, for two neighbouring grid points that see different triangles,
// whether a contour edge of either point's object crosses the segment between them where nothing
// lies in front of it: the crossing is then exact (the projected edge), with no bisection.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "toon/base/default_init_allocator.hpp"
#include "tracer/embree/lines/line_features.hpp"

namespace celray {

class ContourEdges {
public:
    // `quality`: the grid's points per pixel (LineGrid): an edge that meets no grid edge is never
    // asked for, so it is not kept (nor is an object whose image holds no grid line or lies off
    // the image); `keepAll` keeps them, the reference the tests hold the kept ones to.
    ContourEdges(const TraceScene::Impl& traced, const LineFeatures& features, int width, int height, int quality = 1,
                 bool keepAll = false);
    bool any() const { return !tileEdges_.empty(); }
    std::size_t size() const { return edges_; }

    // Whether some contour edge of `object` is filed in the tile of pixel point p.
    bool near(glm::dvec2 p, std::uint32_t object) const;
    // The visible contour edge of the object of hit a or b (at p and q, two neighbouring points of
    // the grid) that crosses the segment from p to q nearest the eye: where along it (0-1) and
    // whose object. False if none; `rays` counts the visibility rays traced.
    bool crossing(glm::dvec2 p, glm::dvec2 q, const LineHit& a, const LineHit& b, double& t, std::uint32_t& owner, std::size_t& rays) const;

private:
    // 64 bytes: only what the crossing test reads per edge; the world ends it needs for the few
    // edges that do cross are made again from the mesh (the same bits as when they were tested).
    struct Edge {
        glm::dvec2 a, b;              // pixel units, origin top-left
        double wa, wb;                // the clip w of each end (perspective-correct interpolation)
        std::uint32_t va, vb;         // the ends' vertices in the object's mesh
        std::uint32_t object;
        std::uint32_t style : 31;     // LineFeatures::styleId of the edge's object and slot
        std::uint32_t border : 1;     // no triangle across: the surface ends here
    };
    int tile(glm::dvec2 p) const;
    glm::dvec3 world(const Edge& e, std::uint32_t vertex) const;

    const TraceScene::Impl& traced_;
    const LineFeatures& features_;
    std::size_t edges_ = 0;
    // Tile k's edges, in the order of the objects and of each object's joined edges (the crossing
    // test breaks ties by it): tileEdges_[tileStart_[k], tileStart_[k + 1]), each edge in every
    // tile it is filed in, so that a tile's edges are read in one run.
    std::vector<std::uint32_t> tileStart_;
    std::vector<Edge, DefaultInitAllocator<Edge>> tileEdges_;  // every one written once: no zeroing first
    std::vector<std::uint8_t> objectHas_;  // per object: it has contour edges
    int tilesX_ = 0, tilesY_ = 0;
};

}  // namespace celray
