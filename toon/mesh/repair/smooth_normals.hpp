#pragma once
// --smooth-angle DEG and a scene object's "smoothAngle": Blender's auto smooth. Normals are smooth
// across an edge whose two faces meet at less than DEG and hard across one above it; a vertex is
// split where the corners around it end up with different normals.
#include <cstddef>

#include <celray/mesh_loader.hpp>

namespace celray {

struct AutoSmoothResult {
    std::size_t sharpEdges = 0;     // edges of the half-edge mesh that bound a smooth fan (borders excluded)
    std::size_t isolatedFaces = 0;  // faces the half-edge mesh could not join (non-manifold), shaded on their own
    std::size_t addedVertices = 0;  // vertices the split added
};

// Replaces arrays.normals (any file normals are ignored) and splits vertices; positions, texture
// coordinates and slots stay as they were per corner. The topology is that of the positions
// welded exactly (vertex_weld.hpp), read as OpenMesh's half-edge mesh would read it (smooth_fans.hpp), so vertices a file split
// along UV seams or hard edges are still neighbours. Each corner's normal is the angle-weighted
// sum of the unit face normals in its smooth fan (the faces around the vertex reached without
// crossing a sharp edge or a border), normalised: Blender's weighting, which does not depend on how
// a polygon was cut into triangles. Edges that are non-manifold (three or more faces, or two
// faces wound against each other) count as sharp. `angleDegrees` must lie in [0, 180].
// Deterministic: per-vertex work runs in parallel but each sum has a fixed order.
// `builder` picks what builds the smooth fans (smooth_fans.hpp); both give the same bits: Fastest
// is the parallel one wherever the surface allows it, OpenMesh always the half-edge mesh (the
// reference the tests hold the other to). `positionsDistinct` says no two vertices share a
// position (a weld by position alone just ran), which saves welding them again.
enum class SmoothFanBuilder { Fastest, OpenMesh };
AutoSmoothResult autoSmoothNormals(MeshArrays& arrays, float angleDegrees, SmoothFanBuilder builder = SmoothFanBuilder::Fastest,
                                   bool positionsDistinct = false);

}  // namespace celray
