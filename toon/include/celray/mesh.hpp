#pragma once
// A triangle mesh as the back ends consume it: flat arrays, no topology. Both Embree and OpenGL
// read these arrays as they are.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>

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

// Slots a mesh may use; a file's material index beyond this is refused as an error.
constexpr std::uint32_t kMaxMaterialSlots = 1u << 16;

struct TriangleMesh {
    std::string source;                  // file it came from, for messages
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // one per vertex, unit length
    // One per vertex (u, v with v up, as OBJ, PLY and OpenGL count it), or empty: the file has none.
    std::vector<glm::vec2> texcoords;
    std::vector<glm::uvec3> triangles;
    // The material slot of each triangle (a scene object's "materials"[slot] shades it); empty
    // means every triangle is slot 0. Kept parallel to `triangles` through every repair.
    std::vector<std::uint32_t> materialSlots;
    // The names the file gave its slots, in slot order (OBJ "usemtl"); may be empty or shorter
    // than the slot count (a PLY material_index has no names).
    std::vector<std::string> materialNames;
    // The materials the file itself defines, in slot order (an OBJ's MTL file, a glTF's materials);
    // empty if it defines none. A scene object that gives no "material"/"materials" uses these.
    std::vector<Material> fileMaterials;
    MeshStats stats;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t triangleCount() const { return triangles.size(); }
    std::uint32_t slotOf(std::size_t triangle) const { return materialSlots.empty() ? 0u : materialSlots[triangle]; }
    // One past the highest slot any triangle uses (1 for a mesh without slots).
    std::uint32_t slotCount() const {
        std::uint32_t highest = 0;
        for (const std::uint32_t s : materialSlots) highest = s > highest ? s : highest;
        return highest + 1;
    }
};

}  // namespace celray
