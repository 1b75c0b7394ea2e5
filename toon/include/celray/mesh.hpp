#pragma once
// A triangle mesh as the back ends consume it: flat arrays, no topology. Both Embree and OpenGL
// read these arrays as they are.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

struct MeshStats {
    std::size_t inputVertices = 0;
    std::size_t inputFaces = 0;          // polygons as the file has them
    std::size_t droppedDegenerate = 0;   // zero-area triangles removed
    std::size_t nonManifoldEdges = 0;    // edges shared by more than two triangles
    std::size_t repairedNormals = 0;     // file normals that were zero, non-finite or far from unit length
    bool normalsFromFile = false;
    bool normalsFlipped = false;
    double signedVolume = 0.0;           // meaningful for closed meshes; negative means wound inward
    bool closed = false;                 // every edge has exactly two triangles
};

struct TriangleMesh {
    std::string source;                  // file it came from, for messages
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // one per vertex, unit length
    std::vector<glm::uvec3> triangles;
    std::vector<std::uint32_t> materialSlots;  // one per triangle, or empty: every triangle slot 0
    MeshStats stats;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return triangles.size(); }
};

}  // namespace celray
