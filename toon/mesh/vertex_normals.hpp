#pragma once
// Vertex normals by OpenMesh's update_normals() rule: each face normal is the normalised
// cross((p2 - p1), (p0 - p1)) and a vertex normal is the normalised sum of the unit normals of the
// faces around it. Computed on the flat arrays, in triangle order, so the result does not depend
// on the thread count.
#include <vector>

#include <glm/glm.hpp>

namespace celray {

glm::vec3 faceNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles);

}  // namespace celray
