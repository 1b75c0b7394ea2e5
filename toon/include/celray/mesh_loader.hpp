#pragma once
// Mesh files to flat triangle arrays, through OpenMesh's readers.
//
// OpenMesh's readers feed an importer interface; celray's importer writes straight into the flat
// arrays Embree and OpenGL need, so no half-edge structure is ever built for rendering. Vertex
// normals come from the file when it has them for every vertex; otherwise they are computed by
// OpenMesh's update_normals() rule (see vertex_normals.hpp), so any OpenMesh-based tool gets the
// same normals.
#include <memory>
#include <string>
#include <vector>

#include <celray/mesh.hpp>

namespace celray {

struct MeshLoadOptions {
    bool flipNormals = false;      // reverse winding and normals of a mesh wound inward
    bool recomputeNormals = false; // ignore normals in the file
};

struct LoadedMesh {
    std::shared_ptr<TriangleMesh> mesh;
    std::vector<std::string> warnings;  // each a full line: "<file>: <what>"
    double readSeconds = 0.0;
    double normalSeconds = 0.0;
};

// The extensions celray reads, lower case with the dot.
const std::vector<std::string>& supportedMeshExtensions();
bool isMeshFile(const std::string& path);

// Throws Error("<path>: <what is wrong>") for a missing or unreadable file, an unknown format,
// a file the reader rejects, no triangles, non-finite values or out-of-range indices.
LoadedMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace celray
