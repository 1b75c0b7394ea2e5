#pragma once
// Private to toon/mesh: the corner normals of auto smooth (smooth_normals.hpp), each corner's
// normalised, angle-weighted sum of the unit face normals in its smooth fan. Two builders of the
// same result: an OpenMesh half-edge mesh, which also takes non-manifold surfaces, and a parallel
// one for the usual surface (every welded vertex one fan of consistently wound faces), about 20
// times faster at 1M triangles; the parallel one gives the OpenMesh one's bits, to the corner.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "toon/mesh/repair/triangle_buckets.hpp"

namespace celray {

struct SmoothFanInput {
    const std::vector<glm::vec3>& positions;
    const std::vector<glm::uvec3>& triangles;
    const std::vector<glm::vec3>& faceNormals;  // unit, or zero for a degenerate face
    const std::vector<std::uint32_t>& welded;   // per vertex, its position's welded vertex
    std::size_t weldedCount;
    double limit;  // radians: edges whose faces meet above it are sharp
};

struct SmoothFans {
    std::unique_ptr<glm::vec3[]> cornerNormals;  // 3 per triangle
    std::size_t sharpEdges = 0;
    std::size_t isolatedFaces = 0;
    // Where the positions were distinct: each vertex's corner ids, increasing (else empty).
    TriangleBuckets<std::uint32_t, std::uint32_t> cornersOfVertex;
};

// The angle of triangle corner `corner`, in double: the weight of the face at that corner.
double cornerAngle(const std::vector<glm::vec3>& positions, const glm::uvec3& t, int corner);

// The angle between two face normals, in double (atan2 keeps small angles exact, where acos of a
// dot product near 1 loses them). Symmetric in its arguments to the bit.
double normalAngle(const glm::vec3& a, const glm::vec3& b);

// Any surface. OpenMesh refuses a face that would make an edge or a vertex non-manifold; such a
// face gets vertices of its own (so all its edges are borders), and the edge that made it fail
// counts as sharp.
SmoothFans smoothFansWithOpenMesh(const SmoothFanInput& in);

// False, with `out` unspecified, where some welded vertex is not one fan of faces wound alike
// (or a face has two corners at one position): then only the OpenMesh builder knows the result.
bool smoothFansInParallel(const SmoothFanInput& in, SmoothFans& out);

}  // namespace celray
