#pragma once
// A scene object's "smoothNormals": N (MeshLoadOptions::smoothNormals): the shading normals of a
// noisy mesh (a scan) smoothed, the positions left as they are, so the bands and the highlight
// stop speckling while the silhouette, the depth and the line pass's face normals stay where the
// surface is.
//
// Each of the N steps replaces every vertex normal with the normalised sum of the normals of the
// triangles around it (their three corners' normals each), itself included: an umbrella average
// over the vertex's one-ring, whose reach grows by a ring per step. Triangles share a vertex only
// by index, so a hard edge (normals split by the file, by auto smooth, by a flat-shaded mesh)
// keeps its two sides apart and stays hard. Each step reads the last one's normals only (a Jacobi
// step) and sums in a fixed order, so the result is the same for any thread count.
#include <vector>

#include <glm/glm.hpp>

namespace celray {

void smoothShadingNormals(std::vector<glm::vec3>& normals, const std::vector<glm::uvec3>& triangles, int steps);

}  // namespace celray
