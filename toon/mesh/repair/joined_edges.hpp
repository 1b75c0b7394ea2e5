#pragma once
// Each welded edge that joins two triangles, once, with the four corners around it (and each border
// edge, with its three), in clusters a
// camera can rule out as a whole. The contour line pass tests every joined edge of a mesh against
// the camera on every frame (are its two faces one towards the eye and one away?); on a smooth
// closed mesh all but a thin band of edges face one way, so a cluster whose faces provably all
// face the camera, or all face away from it, holds no contour edge and is skipped unread. A
// property of the mesh alone: built once per mesh and shared by every instance and every frame.
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh.hpp>
#include "toon/mesh/repair/triangle_adjacency.hpp"

namespace celray {

inline constexpr std::uint32_t kBorderEdge = 0xffffffffu;  // JoinedEdge::p of an edge with no triangle across

// A border is listed too: an open mesh's rim (or a non-manifold edge) ends the surface, so the
// contour pass draws it wherever it is seen, facing or not.
struct JoinedEdge {
    std::uint32_t a, b;      // the edge's ends, as corners (k, k+1) of `triangle`
    std::uint32_t o, p;      // the far corner of `triangle` and of the triangle across (kBorderEdge: none)
    std::uint32_t triangle;  // the lower of the two triangles (a border's only one)
    std::uint32_t across;    // the triangle across, its top bit set where its winding runs against `triangle`'s
};
inline constexpr std::uint32_t kAcrossFlipped = 0x80000000u;

// A patch of joined edges (near each other in space), bounded: every end `a` of its edges lies within `radius` of
// `center`, and both faces' normals, oriented as `triangle`'s winding continues across the edge,
// lie within the cone about the unit `axis` whose half-angle has cosine `cosHalf` (and sine
// `sinHalf`). `bounded` is false where no useful cone exists (normals spread over a half-space or
// more, a face too thin for its normal to decide its side, or a border among its edges): such a
// cluster is always tested.
struct JoinedEdgeCluster {
    std::uint32_t begin, end;  // the edges order[begin, end)
    glm::dvec3 center{0.0}, axis{0.0};
    double radius = 0.0, cosHalf = -1.0, sinHalf = 0.0;
    bool bounded = false;
};

struct JoinedEdges {
    std::vector<JoinedEdge> edges;  // in the order of their lower triangle, then its corner
    // The edges' indices in patches: sorted along a Morton curve through the mesh's box, so that
    // each run of kJoinedEdgeCluster is compact and its normals' cone narrow, whatever order the
    // file stores its triangles in.
    std::vector<std::uint32_t> order;
    std::vector<JoinedEdgeCluster> clusters;
    // Each triangle's unit normal, by its winding; zero for a triangle too thin for its normal to
    // decide its side (as for the clusters).
    std::vector<glm::vec3> faceNormals;
};

inline constexpr std::uint32_t kJoinedEdgeCluster = 64;  // edges per cluster

// Deterministic for any thread count.
JoinedEdges joinedEdges(const TriangleMesh& mesh, const TriangleAdjacency& adjacency);

// Whether some edge of the cluster may have one face towards and one away from a camera whose
// centre of projection is `centre` (homogeneous, in the mesh's own space: (eye, 1) for a
// perspective camera, (direction towards the eye, 0) for a parallel one). False only when every
// face of the cluster provably lies on one side, with a wide margin over the rounding of the
// exact per-edge test in the image.
bool clusterMayHoldContour(const JoinedEdgeCluster& cluster, const glm::dvec4& centre);

// The same for one edge, from its two faces' normals at its end `a` (world space of the mesh):
// false only when both faces provably face the camera, or both face away. A few multiply-adds,
// against the four projections of the exact test it spares.
inline bool edgeMayBeContour(const JoinedEdges& joined, const JoinedEdge& e, const glm::vec3& a, const glm::dvec4& centre) {
    if (e.p == kBorderEdge) return true;
    const glm::dvec3 g = glm::dvec3(centre) - centre.w * glm::dvec3(a);
    const glm::dvec3 n1(joined.faceNormals[e.triangle]);
    glm::dvec3 n2(joined.faceNormals[e.across & ~kAcrossFlipped]);
    if (e.across & kAcrossFlipped) n2 = -n2;
    const double d1 = glm::dot(n1, g), d2 = glm::dot(n2, g);
    // Far above the rounding of the stored normals (float) and of the exact test in the image.
    const double margin = 1e-4 * (std::abs(g.x) + std::abs(g.y) + std::abs(g.z));
    return !((d1 > margin && d2 > margin) || (d1 < -margin && d2 < -margin));
}

}  // namespace celray
