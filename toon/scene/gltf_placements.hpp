#pragma once
// A glTF file's meshes as celray traces them: each glTF mesh finished once (twice where some node
// mirrors it) and placed by its nodes. What a bare glTF scene and a scene object whose mesh is a
// glTF share, so a mesh placed by many nodes costs its own memory once, not once per node.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/mesh_loader.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"

namespace celray {

struct GltfPlacement {
    std::size_t part = 0;   // into FinishedGltf::parts
    glm::mat4 world{1.0f};  // the node's transform in the file's coordinates
    std::string node;       // the node's name, or "node N"
    std::size_t visit = 0;  // GltfInstance::visit
};

struct FinishedGltf {
    std::vector<LoadedMesh> parts;
    std::vector<GltfPlacement> placements;  // the file's node instances with triangles, in order
    GltfRig rig;                            // to pose the placements again (GltfContent::rig)
};

// A mirrored instance's mesh has its winding reversed so the node's transform turns it back; the
// parts' warnings and times are theirs (LoadedMesh). Throws Error("<path>: ...") as finishMesh does.
FinishedGltf finishGltfPlacements(const GltfContent& content, const std::string& path, const MeshLoadOptions& options);

}  // namespace celray
