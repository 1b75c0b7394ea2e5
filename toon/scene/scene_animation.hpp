#pragma once
// A scene's glTF animation: which objects (and, for a bare glTF scene, the camera and the lights)
// follow which node of which file, and the animation each file plays. Made by the loaders
// (LoadedScene::animation); posed for any time by poseScene, so what a frame shows depends on its
// time alone and frame K of a sequence is frame K rendered alone.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <celray/scene.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"
#include "toon/scene/gltf_placements.hpp"

namespace celray {

struct AnimatedGltf {
    std::string source;  // the glTF file
    GltfRig rig;
    std::size_t animation = 0;  // into rig.animations: the one played
    struct Object {
        std::size_t object = 0;  // into Scene::objects
        std::size_t visit = 0;   // into rig.visits
        glm::mat4 prefix{1.0f};  // the scene object's own model, before the node's world
    };
    std::vector<Object> objects;
};

struct SceneAnimation {
    std::vector<AnimatedGltf> files;  // each file that plays an animation
    std::string name;                 // the animation played (the first file's), for messages
    double fps = 0.0;                 // a scene file's "fps"; 0: not given
    double duration = 0.0;            // the longest played, seconds

    // A bare glTF scene's camera and lights follow their nodes in files[0] (where the file gave them).
    bool bareScene = false;
    std::optional<GltfCamera> camera;  // the camera the scene was placed with
    Camera restCamera;                 // as the loader placed it; another camera (--eye, --view) is not animated
    float cameraDistance = 1.0f;       // eye to target, kept: only the direction matters to the view
    std::vector<GltfLight> lights;     // the file's, key first, as far as celray uses them
    bool lightBehindEye = false;       // no light in the file: the bare-mesh light follows the camera
};

// `out` (a copy of `base`, the scene as loaded) at `seconds` of the animation: the bound objects'
// models, and a bare glTF scene's camera and lights. Everything else is left as it is.
void poseScene(const SceneAnimation& animation, double seconds, const Scene& base, Scene& out);

// The animation to play of a glTF file: `wanted` by name, else the first; none when the file has
// none and nothing was asked for. Throws Error("<path>: has no animation named "x" (its
// animations: "a", "b")").
// A scene file's glTF objects as loadSceneMeshes made them: object `first` onwards, `count` of
// them, are the placements of `file` under `prefix` (the described object's model); they play
// `wanted` (empty: the file's first). Adds them to `animation` where the file has animations.
void bindGltfObjects(SceneAnimation& animation, const FinishedGltf& file, const std::string& path, std::size_t first,
                     const glm::mat4& prefix, const std::string& wanted);

std::optional<std::size_t> chooseGltfAnimation(const GltfRig& rig, const std::string& wanted, const std::string& path);

}  // namespace celray
