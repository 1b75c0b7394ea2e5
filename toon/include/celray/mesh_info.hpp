#pragma once
// A mesh's topology and feature edges, computed once per mesh: the numbers `celray info` prints,
// and the crease and border edges a line pass can draw exactly on the mesh (split or smoothed
// normals do not move them). Vertices are welded by position first, so a mesh stored with split
// vertices (a flat-shaded cube as 24 vertices, one vertex per face corner) has the topology of
// its surface: the flat cube is closed, with 12 crease edges.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh.hpp>

namespace celray {

constexpr float kDefaultCreaseAngleDegrees = 30.0f;

// Bits of an edge's kind. A non-manifold edge is never also a border or a crease (it has no one
// dihedral angle); border and crease exclude each other.
enum FeatureEdgeKind : std::uint8_t {
    kBorderEdge = 1,       // one triangle
    kCreaseEdge = 2,       // two triangles whose face normals differ by more than the crease angle
    kNonManifoldEdge = 4,  // more than two triangles
};

struct FeatureEdge {
    std::uint32_t a = 0, b = 0;  // into MeshInfo::weldedPositions, a < b
    std::uint8_t kind = 0;       // FeatureEdgeKind bits
};

struct MeshInfo {
    float creaseAngleDegrees = kDefaultCreaseAngleDegrees;
    std::size_t vertices = 0;        // as the mesh holds them
    std::size_t weldedVertices = 0;  // distinct positions
    std::size_t triangles = 0;
    std::size_t edges = 0;           // distinct edges between welded vertices
    std::size_t borderEdges = 0;
    std::size_t nonManifoldEdges = 0;
    std::size_t creaseEdges = 0;
    // Edges whose two triangles run them the same way: the winding flips there. Their dihedral
    // angle is measured with one normal reversed, so a flip alone makes no crease.
    std::size_t windingFlipEdges = 0;
    bool closed = false;             // every edge has exactly two triangles
    double signedVolume = 0.0;       // exact for a closed mesh; negative: wound inward
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};

    std::vector<glm::vec3> weldedPositions;
    std::vector<std::uint32_t> weldedIndex;  // per mesh vertex, its entry in weldedPositions
    std::vector<FeatureEdge> featureEdges;   // every border, crease and non-manifold edge, sorted by (a, b)
    // Per triangle, per edge k (from corner k to corner k + 1 mod 3): its FeatureEdgeKind bits, 0
    // for an ordinary edge.
    std::vector<std::array<std::uint8_t, 3>> triangleEdgeKinds;
};

// Throws Error("<mesh.source>: ...") for a crease angle outside [0, 180] degrees. Identical
// results for any thread count.
MeshInfo describeMesh(const TriangleMesh& mesh, float creaseAngleDegrees = kDefaultCreaseAngleDegrees);

}  // namespace celray
