#pragma once
// Vertex normals by OpenMesh's update_normals() rule: each face normal is the normalised
// cross((p2 - p1), (p0 - p1)) and a vertex normal is the normalised sum of the unit normals of the
// faces around it. Computed on the flat arrays, in triangle order, so the result does not depend
// on the thread count.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

glm::vec3 faceNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles);

// The same rule summed per file position rather than per vertex: vertex v stands for position
// positionOfVertex[v] (a number below positions.size(), whose coordinates are v's). Vertices a
// file split only by their normal or texture indices (an OBJ's "f 1/1/1 ..." and "f 1/2/2 ...")
// share the normal of their position, as OpenMesh and Blender compute it, so the split shows no
// crease. With positionOfVertex[v] == v for all v, bit for bit computeVertexNormals.
std::vector<glm::vec3> computePositionNormals(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                                              const std::vector<std::uint32_t>& positionOfVertex);

}  // namespace celray
