#pragma once
// Vertices that sit at the same position are one point of the surface, whatever the file did with
// them: a flat-shaded cube stored as 24 vertices, an OBJ or PLY with one vertex per face corner.
// Topology (which triangles share an edge) is that of the welded mesh.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

struct WeldedVertices {
    std::vector<glm::vec3> positions;  // each distinct position once, in order of first appearance
    std::vector<std::uint32_t> index;  // per input vertex, its entry in `positions`
};

// Exact equality of coordinates (-0 and +0 are equal): a weld with a tolerance is not transitive
// and would join separate vertices of a fine mesh.
WeldedVertices weldByPosition(const std::vector<glm::vec3>& positions);

}  // namespace celray
