#pragma once
// --weld and a scene object's "weld": true. A file that stores one vertex per face corner (a PLY
// exported split at every face, a flat-shaded cube of 24 vertices) has no shared vertices, so
// nothing smooth can be computed from it; welding makes coincident corners one vertex again.
#include <cstddef>

#include <celray/mesh_loader.hpp>

namespace celray {

// Merges vertices whose positions are exactly equal (-0 equals +0; no tolerance, as
// vertex_weld.hpp explains), whose texture coordinates are equal where the mesh has them (a UV seam
// stays two vertices), and, when `matchNormals`, whose normals are equal too (a hard edge the file
// gives by splitting its vertices stays hard). The first vertex of each group survives, in order of
// first appearance; triangles are renumbered, slots and normals move with them. Returns the number
// of vertices merged away.
std::size_t weldMeshVertices(MeshArrays& arrays, bool matchNormals);

// Vertex normals by computeVertexNormals' rule (vertex_normals.hpp), summed over every face at a
// position rather than at a vertex: after a weld, the vertices a UV seam keeps apart get the same
// normal, so the seam does not show as a crease.
std::vector<glm::vec3> normalsAcrossSeams(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);

}  // namespace celray
