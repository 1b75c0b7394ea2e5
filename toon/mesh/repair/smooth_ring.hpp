#pragma once
// Private to toon/mesh: one welded vertex's ring of corners and the smooth fans around it, the
// per-vertex step both parallel auto smooth builders share (smooth_fans.cpp, which hands its corner
// normals to the split, and smooth_distinct.cpp, which splits in the same pass). Each fan is summed
// in OpenMesh's order: from the face after a break, turning counter-clockwise; a ring without a
// break from the half-edge OpenMesh keeps at the vertex, the one of its last face (the face that
// closed the ring), so the sums are the half-edge mesh's to the bit.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

struct SmoothRing {
    // Per corner of the vertex, in the order given: the far ends of its outgoing and incoming
    // edges, its face's unit normal (zero for a degenerate face; filled by the caller), and what
    // smoothRingNormals computes: the corner's normal.
    std::vector<std::uint32_t> outs, ins;
    std::vector<glm::vec3> faces, normals;
    // Working space: succ is the next corner counter-clockwise (the face across the corner's
    // incoming edge), pred the one before (across its outgoing edge); -1 at a border.
    std::vector<std::pair<std::uint32_t, int>> byOut;
    std::vector<int> succ, pred;
    std::vector<unsigned char> breaks;
    std::vector<glm::dvec3> weights;
};

struct SmoothRingCorners {
    std::uint32_t vertex;                     // the welded vertex
    const std::uint32_t* corners;             // its corner ids (3 * triangle + corner), n of them
    int n;
    const std::vector<glm::vec3>& positions;  // the corner angles' weights are taken here
    const std::vector<glm::uvec3>& triangles;
    double limit, cosLimit;                   // radians, and its cosine
};

// Sets ring.outs, ring.ins from `welded` (the triangles in welded vertices).
void gatherSmoothRing(SmoothRing& ring, const SmoothRingCorners& at, const std::vector<glm::uvec3>& welded);

// With outs, ins and faces set: ring.normals for every corner, and `sharp` counts the sharp edges
// whose lower end is this vertex. False where the vertex is not one fan of faces wound alike (or
// a face has two corners at it): then only OpenMesh knows the result.
bool smoothRingNormals(SmoothRing& ring, const SmoothRingCorners& at, std::size_t& sharp);

}  // namespace celray
