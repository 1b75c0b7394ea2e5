#pragma once
// Scene files (JSON, keys documented in scenes/README.md) and bare mesh files to a Scene.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <celray/lights.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

struct SceneAnimation;

// A parsed scene file before its meshes are read: what the fuzzer exercises, and what tools that
// only inspect a scene need.
struct SceneDescription {
    Scene scene;                          // objects[i].mesh is still empty
    std::vector<std::string> meshPaths;   // one per object, resolved against the scene file's folder
    std::vector<bool> flipNormals;        // one per object
    // One per object: whether it gives "material" or "materials". An object that does not takes
    // the materials its mesh file defines (TriangleMesh::fileMaterials), if any. Missing: false.
    std::vector<bool> materialGiven;
    // One per object where the file says (missing or shorter: the load options decide): its "weld"
    // and "smoothAngle", which override SceneLoadOptions for that object's mesh.
    std::vector<std::optional<bool>> weld;
    std::vector<std::optional<float>> smoothAngle;
    std::vector<int> smoothNormals;  // one per object (missing: 0): MeshLoadOptions::smoothNormals
    // One per object (missing: empty): its "animation", the glTF mesh's animation to play by name
    // (empty: SceneLoadOptions::animationName, else the file's first).
    std::vector<std::string> animations;
    double fps = 0.0;  // "fps": frames a second of the glTF animations; 0: not given (the command's)
    // Key paths the file sets that no preset's shading reads ("light.color",
    // "objects[2].material.specularColor"): the seed declares them, so they are accepted.
    std::vector<std::string> ignoredKeys;
};

// Throws Error("<source>: <what>") for malformed JSON (with line and column), a key given twice in
// one object, a top level that is not an object, an unknown or mistyped key, or a value out of range.
SceneDescription parseSceneDescription(const std::string& jsonText, const std::string& source);

struct SceneLoadOptions {
    bool flipNormals = false;       // applies to every mesh
    bool recomputeNormals = false;  // ignore normals in mesh files
    bool weld = false;                 // MeshLoadOptions::weld for every object that does not say
    std::optional<float> smoothAngle;  // MeshLoadOptions::smoothAngle likewise
    int width = 0, height = 0;      // when positive, replace the scene's image size (before framing a bare mesh)
    // A bare glTF scene's camera by name (empty: its first camera in node order). Naming one for
    // any other file, or a name the file lacks, is an error.
    std::string cameraName;
    // The glTF animation to play by name (empty: each glTF file's first, where it has one). A name
    // no glTF file of the scene has is an error that lists the ones it has.
    std::string animationName;
    // Called once, on the loading thread, when every mesh's positions and triangles are final and
    // each object has its mesh, before the normals, the topology summaries and a bare mesh's
    // framing are made: a caller can start the BVH build from a copy of the scene and let it run
    // beside them. The scene passed is moved and filled in afterwards, and the meshes' normals and
    // stats are written meanwhile: keep a copy, and read only the objects, their models and the
    // meshes' positions and triangles. Not called for a glTF scene (its meshes load one by one).
    std::function<void(const Scene&)> onGeometryReady;
};

struct LoadedScene {
    Scene scene;
    std::vector<std::string> warnings;
    double loadSeconds = 0.0;     // reading and parsing files (meshes read in parallel)
    double normalSeconds = 0.0;   // normals, summed over meshes
    std::size_t triangles = 0;
    std::vector<std::string> ignoredKeys;  // SceneDescription::ignoredKeys
    // The glTF animation the scene plays (what moves, and how, at any time); null when nothing is
    // animated. The scene above is the rest pose: a host poses a time of it (toon/scene/scene_animation.hpp).
    std::shared_ptr<const SceneAnimation> animation;
};

// The background of a bare mesh file: light and neutral, so the black outline and every band of
// any material stand out against it (a JSON scene's default stays black, as the seed clears).
inline const glm::vec3 kBareMeshBackground{0.82f, 0.85f, 0.88f};

// A JSON scene file, a glTF file (its own camera and first KHR_lights_punctual light where it has
// them, else the bare-mesh rules; one object per node with a mesh), or a bare mesh file framed by frameScene() (<celray/framing.hpp>), with what a user should be told
// about it (warnings, each a full line "<file>: <what>") and the time it took.
LoadedScene loadSceneFile(const std::string& path, const SceneLoadOptions& options = {});

// The same, the scene alone. Throws Error("<file>: <what is wrong>").
Scene loadScene(const std::string& path, const SceneLoadOptions& options = {});

// Reads the meshes a description names (each distinct file once, in parallel).
LoadedScene loadSceneMeshes(SceneDescription description, const SceneLoadOptions& options = {});

// Blocks of a scene file read one at a time by the scene file's own reader: the same keys, defaults,
// checks and one-line messages ("<source>: <where>.<key>: <what is wrong>"; scenes/README.md).
// For a host that takes these settings in another form and should refuse what a file refuses, in
// the file's words: the Python module writes its arguments as the block's JSON and reads it here.
// Each function changes its target only when the whole block is valid.

// The keys of a "toon" block present in `jsonText` over `toon`, each overriding what `toon` has as
// a file's keys override its preset: "preset" (when given, the settings start again from that
// preset), "lighting", the numbers, "silhouetteLine", and the general model's keys (bands, ramp,
// softness, shadowColor, shadowTint, highlight, rim). A ramp's file is relative to `source`'s
// folder. `where` names the block in messages ("toon"; "" for a block standing alone).
void readToonBlock(const std::string& jsonText, ToonPreset& toon, const std::string& source, const std::string& where);

// The keys of a "lines" block present in `jsonText` over `style`, as an object's own block reads
// them ("priority" too). A block given turns the lines on unless it says "enabled": false, as in a
// file; the whole style is then checked (validateLineStyle).
void readLinesBlock(const std::string& jsonText, LineStyle& style, const std::string& source, const std::string& where);

// One entry of a "lights" list alone, with the checks every entry gets (validateLight); which
// entry is the key ("key", "ambientStrength" on the key only) comes with the list.
Light readLightEntry(const std::string& jsonText, const std::string& source, const std::string& where);

// A "lights" list (`jsonText` is its array) replaces scene.lights, the key light first. Messages
// start with scene.source and name "lights[i]" (the file's index), as a file's do.
void readLightsBlock(const std::string& jsonText, Scene& scene);

// The output keys of an "image" block present in `jsonText` over `image`: "alpha", "colorSpace",
// "filter" (a filter without "width" gets its type's default) and "aovs" (replacing the list).
// The image's other keys (size, samples, background) are not read here.
void readImageOutputBlock(const std::string& jsonText, ImageSettings& image, const std::string& source, const std::string& where);

}  // namespace celray
