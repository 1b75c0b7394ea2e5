#pragma once
// What a mesh file holds besides its triangles, for `celray info`: one line of text per mesh,
// material, camera, light and ignored feature. Not public: a host program loads the mesh
// (loadMesh) or the scene (loadScene) and reads the data itself.
#include <string>
#include <vector>

namespace celray {

// Empty lists for formats that have none of these (OBJ, PLY, OFF, STL); a glTF file fills them.
// Throws Error("<path>: ...") as loadMesh does.
struct MeshFileContents {
    std::vector<std::string> meshes;     // "name: N primitives, T triangles, normals from the file, texture coordinates"
    std::vector<std::string> materials;  // "name: diffuse r g b, texture PATH; unused by the toon model: ..."
    std::vector<std::string> cameras;
    std::vector<std::string> lights;
    std::vector<std::string> animations; // "name: 2.5 s, 3 channels (translation, rotation), LINEAR" (the first is played by default)
    std::vector<std::string> ignored;    // extensions, skins, animations, morph targets, other primitive modes
};
MeshFileContents describeMeshFileContents(const std::string& path);

}  // namespace celray
