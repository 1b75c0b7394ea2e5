#pragma once
// Private to toon/mesh: auto smooth of a mesh whose positions are distinct (just welded by
// position), its fans and its split in one parallel pass over the vertices: each vertex's ring
// (smooth_ring.hpp) gives its corners' normals, which are numbered there and then, so no array of
// corner normals (36 MB at 1M triangles) is made, and where no vertex splits (a smooth surface)
// positions and triangles stay as they are. The bits are those of autoSmoothNormals' other paths.
#include "toon/mesh/repair/smooth_normals.hpp"

namespace celray {

// False, with `arrays` untouched, where some vertex is not one fan of faces wound alike (then only
// OpenMesh's half-edge mesh knows the result) or the corners do not fit 32 bits.
bool autoSmoothDistinctPositions(MeshArrays& arrays, double limitRadians, AutoSmoothResult& result);

}  // namespace celray
