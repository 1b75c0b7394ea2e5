#pragma once
// Meshes generated in code: for tests with analytic answers, the default scene, and the bench's
// tessellation series. Normals are the exact surface normals, not averaged face normals.
#include <string>

#include <celray/mesh.hpp>

namespace celray {

// Latitude-longitude sphere; (2 * segments * (rings - 1)) triangles.
TriangleMesh makeSphere(const glm::vec3& center, float radius, int segments, int rings);

// Square in the y = height plane, facing +y, split into cells x cells quads.
TriangleMesh makeGroundPlane(float halfSize, float height, int cells);

// Torus around the y axis.
TriangleMesh makeTorus(const glm::vec3& center, float majorRadius, float minorRadius, int majorSegments, int minorSegments);

// A sphere with about `triangles` triangles (for size series).
TriangleMesh makeSphereWithTriangles(std::size_t triangles, float radius = 1.0f);

// Writes the mesh as PLY with vertex normals; binary little-endian or ASCII. Atomic like images.
void writePly(const std::string& path, const TriangleMesh& mesh, bool binary = true);

}  // namespace celray
