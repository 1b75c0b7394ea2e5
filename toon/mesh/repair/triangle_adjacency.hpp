#pragma once
// Which triangle lies across each edge of each triangle, with the corners welded by position: a
// flat-shaded cube stored as 24 vertices is still one closed surface. The line pass reads it to
// tell a fold (an occlusion inside one object) from two triangles that meet, and the crease test
// to tell a hard edge from a smooth one.
//
// Built by a parallel counting sort of the welded edges (edge_buckets.hpp), not by OpenMesh's
// half-edge mesh: OpenMesh adds the faces one by one, serially (1.0-1.2 s for a 1M-triangle sphere,
// weld included, against 0.2-0.45 s for this on two busy cores, and this one scales with the
// cores), and it refuses a face that would make an edge non-manifold, where this only has to say
// "no single neighbour" there.
#include <array>
#include <cstdint>
#include <vector>

#include <celray/mesh.hpp>

namespace celray {

inline constexpr std::uint32_t kNoTriangle = 0xffffffffu;

struct TriangleAdjacency {
    // across[t][k]: the triangle on the other side of triangle t's edge from corner k to corner (k+1)%3,
    // with corners welded by position; kNoTriangle at a border or a non-manifold edge.
    std::vector<std::array<std::uint32_t, 3>> across;
    // bit k of smoothAcross[t]: the shading normals at both ends of that edge are the same on both sides
    // (the mesh's vertex normals are shared or equal); clear at a hard edge / auto-smooth boundary / split normal.
    std::vector<std::uint8_t> smoothAcross;
};

// Deterministic for any thread count. An edge used by exactly two triangles joins them, whichever
// way each is wound (a mesh wound inconsistently still has neighbours); an edge of a triangle with
// two corners at one position joins nothing.
TriangleAdjacency triangleAdjacency(const TriangleMesh& mesh);

}  // namespace celray
