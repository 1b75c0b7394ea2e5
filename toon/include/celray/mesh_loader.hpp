#pragma once
// Mesh files to flat triangle arrays, through OpenMesh's readers.
//
// OpenMesh's readers feed an importer interface; celray's importer writes straight into the flat
// arrays Embree and OpenGL need, so no half-edge structure is ever built for rendering. Vertex
// normals come from the file when it has them for every vertex; otherwise they are computed by
// OpenMesh's update_normals() rule (see vertex_normals.hpp), so any OpenMesh-based tool gets the
// same normals.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <celray/mesh.hpp>

namespace celray {

// The most steps of normal smoothing (MeshLoadOptions::smoothNormals) a scene may ask for: far
// beyond what a scan's noise needs, and each step costs a pass over the mesh.
inline constexpr int kMaxNormalSmoothingSteps = 100;

struct MeshLoadOptions {
    bool flipNormals = false;      // reverse winding and normals of a mesh wound inward
    bool recomputeNormals = false; // ignore normals in the file
    // Merge vertices at exactly the same position (and the same texture coordinates, where the mesh
    // has them) after the repairs; normals are then recomputed from the welded mesh, unless the
    // file's own are kept (they are, unless recomputeNormals or smoothAngle is set): then only
    // vertices with equal normals merge, so the file's hard edges stay hard.
    bool weld = false;
    // Blender's auto smooth, in degrees from 0 to 180: normals smooth across edges whose faces meet
    // below this angle and hard across the rest (vertices split there); replaces the file's normals.
    std::optional<float> smoothAngle;
    // Steps of smoothing of the shading normals (normal_smoothing.hpp, up to 100), after they are
    // made: a noisy scan's bands and highlight stop speckling; the positions do not move. 0: none.
    int smoothNormals = 0;
    // Return once the positions and triangles are final (checked, repaired), leaving the normals
    // and the topology summary (its warnings, the mesh's stats) to completeMeshAnalysis(): a caller
    // can build a BVH from the geometry meanwhile. Ignored where making the normals changes the
    // geometry or must come before it (weld, smoothAngle, smoothNormals, flipNormals): then all is done at once.
    bool deferAnalysis = false;
};

struct LoadedMesh {
    std::shared_ptr<TriangleMesh> mesh;
    std::vector<std::string> warnings;  // each a full line: "<file>: <what>"
    double readSeconds = 0.0;
    double normalSeconds = 0.0;
    // What MeshLoadOptions::deferAnalysis left to do; empty when nothing is left.
    std::function<void(LoadedMesh&)> pendingAnalysis;
};

// A mesh as a host program holds it. Normals are optional: one per vertex, or none (then they are
// computed by the rule above). Material slots are optional too: one per triangle, or none (every
// triangle slot 0).
struct MeshArrays {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;  // indices into positions, counter-clockwise seen from the front
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;          // per vertex, optional
    std::vector<std::uint32_t> materialSlots;  // per triangle
    std::vector<std::string> materialNames;    // per slot, optional
    // The file's own materials per slot (TriangleMesh::fileMaterials); optional, but when given it
    // covers every slot a triangle uses.
    std::vector<Material> fileMaterials;
};

// A mesh built in code gets the checks and repairs a file gets: non-finite coordinates, indices out
// of range, a normal count that is not the vertex count and a slot count that is not the triangle
// count are errors; zero-area triangles are
// dropped and warned; broken normals are recomputed. `name` starts every message and stands for the
// file in messages. Throws Error("<name>: <what is wrong>").
LoadedMesh meshFromArrays(MeshArrays arrays, const std::string& name, const MeshLoadOptions& options = {});

// Runs what deferAnalysis left (normals, topology summary, their warnings and times) on a mesh
// whose geometry no one is changing; reading its positions and triangles meanwhile is safe. A
// mesh with nothing pending is left as it is.
void completeMeshAnalysis(LoadedMesh& mesh);

// The extensions celray reads, lower case with the dot.
const std::vector<std::string>& supportedMeshExtensions();
bool isMeshFile(const std::string& path);
// A glTF 2.0 file (.gltf or .glb): a mesh for loadMesh (its scene flattened) and a scene of its own.
bool isGltfFile(const std::string& path);

// Throws Error("<path>: <what is wrong>") for a missing or unreadable file, an unknown format,
// a file the reader rejects, no triangles, non-finite values or out-of-range indices.
LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace celray
