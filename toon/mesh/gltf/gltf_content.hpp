#pragma once
// A glTF file as celray draws it: its meshes as flat arrays in their own coordinates, the node
// instances that place them, the materials, cameras and lights, and what will be ignored. Read by
// the mesh loader (flattened into one mesh), the bare-scene loader (one object per instance) and
// `celray info`.
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>
#include <celray/mesh_loader.hpp>
#include "toon/mesh/gltf/gltf_accessors.hpp"
#include "toon/mesh/gltf/gltf_animation.hpp"

namespace celray {

struct GltfInstance {
    std::size_t mesh = 0;  // into GltfContent::meshes
    glm::mat4 world{1.0f};
    std::string node;      // the node's name, or "node N"
    std::size_t visit = 0; // into GltfRig::visits: where the walk met the node
};

// The scene's node hierarchy as the walk met it, so a pose can be composed again: a node reached
// along two paths is two visits (each with its own world transform), as it is drawn twice.
struct GltfVisit {
    int node = 0;
    int parent = -1;  // the visit of its parent, always earlier; -1 for a root
};

struct GltfRig {
    std::vector<GltfNodeRest> rests;  // per node
    std::vector<GltfVisit> visits;    // parents before children
    std::vector<GltfAnimation> animations;
};

// The world transform of every visit for the nodes' local transforms `locals` (gltfPose): with
// the rest pose, exactly the worlds the walk gave the instances, cameras and lights.
std::vector<glm::mat4> gltfVisitWorlds(const GltfRig& rig, const std::vector<glm::mat4>& locals);

struct GltfCamera {
    std::string name;      // the camera's name, or "camera N"
    glm::mat4 world{1.0f}; // of the node that holds it: the camera looks along its -Z, up +Y
    std::size_t visit = 0;
    float yfovDegrees = 45.0f;
    float znear = 0.1f;
    float zfar = 0.0f;     // 0: infinite (the loader picks a far plane from the scene's size)
    bool orthographic = false;  // then ymag (half the view's height) replaces yfovDegrees
    float ymag = 1.0f;
};

struct GltfLight {
    std::string name;
    std::string type;      // "point", "directional" or "spot"
    glm::mat4 world{1.0f}; // of the node that holds it: directional and spot lights shine along -Z
    std::size_t visit = 0;
    glm::vec3 color{1.0f};
    float innerConeAngle = 0.0f, outerConeAngle = 0.7853982f;  // radians, spot lights (glTF's defaults)
};

struct GltfMeshSummary {
    std::string name;
    std::size_t primitives = 0;
    std::size_t triangles = 0;
    bool normals = false;     // every drawn primitive had NORMAL
    bool texcoords = false;   // some drawn primitive had TEXCOORD_0
};

struct GltfContent {
    std::string source;
    // One per glTF mesh, in its own coordinates; a mesh without triangles has empty arrays. Slot k
    // of every mesh is glTF material k (one more slot, the default material, for primitives
    // without one); each mesh's fileMaterials are all of `materials`.
    std::vector<MeshArrays> meshes;
    std::vector<GltfMeshSummary> summaries;
    std::vector<GltfInstance> instances;  // the chosen scene's nodes with a mesh, depth first in node order
    std::vector<Material> materials;
    std::vector<std::string> materialNames;
    std::vector<std::string> materialNotes;  // per material: its texture and the inputs the toon model ignores
    std::vector<GltfCamera> cameras;         // perspective and orthographic cameras in node order
    std::vector<GltfLight> lights;           // KHR_lights_punctual lights in node order
    GltfRig rig;                             // the hierarchy and the animations, to pose the file again
    std::vector<std::string> ignored;        // what the file has that celray ignores, one phrase each
    std::vector<std::string> warnings;       // full lines "<file>: <what>"
};

// Throws Error("<name>: <what>") for a file tinygltf rejects, a required extension celray lacks,
// accessors out of bounds, no triangle primitive, a node cycle.
GltfContent gltfContent(const tinygltf::Model& model, const std::string& name);
GltfContent readGltfContent(const std::string& path);

// Every instance's mesh moved into the file's coordinates (node transforms applied, winding kept
// front-facing under mirroring transforms), as one mesh with one slot per material.
MeshArrays flattenGltf(const GltfContent& content);

// Appends the triangles of one primitive to `part` (split per face with flat normals when the
// primitive has no NORMAL, as the spec says; TEXCOORD_0 with v turned up). Returns false, adding
// nothing, for a mode that is not triangles (points, lines). Throws GltfFault.
bool appendGltfPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, std::uint32_t slot, MeshArrays& part,
                         GltfMeshSummary& summary);

// glTF materials to celray's, with their notes (texture references resolved against the file).
void readGltfMaterials(const tinygltf::Model& model, const std::string& name, GltfContent& out);

}  // namespace celray
