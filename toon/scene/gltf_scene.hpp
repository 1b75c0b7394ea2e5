#pragma once
// A glTF file as a scene of its own (`celray render model.glb`).
#include <celray/scene_file.hpp>
#include "toon/mesh/gltf/gltf_content.hpp"

namespace celray {

// One object per node instance (so outlines between objects are drawn), the file's camera (the
// first, or options.cameraName) and its first punctual light; without them the bare-mesh framing
// and light rules. Throws Error("<path>: <what>").
LoadedScene loadGltfScene(const std::string& path, const SceneLoadOptions& options);

// The camera at the node transform `world` (as GltfCamera::world): eye, up and the target
// `distance` along the view. An infinite projection's far plane is fitted to the scene again.
void aimGltfCamera(Scene& scene, const GltfCamera& camera, const glm::mat4& world, float distance);

// scene.lights from the file's lights: the first is the key light (its type and place set, its other
// settings kept), the rest fill lights, up to celray's maximum. Warnings only where `warnings` is given.
void placeGltfLights(Scene& scene, const std::vector<GltfLight>& lights, const std::string& source, std::vector<std::string>* warnings);

}  // namespace celray
