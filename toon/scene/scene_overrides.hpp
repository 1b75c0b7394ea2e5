#pragma once
// Private to toon/scene: an object's and a material's own "lines" and "toon" blocks, each merged
// key by key over the style it overrides (material over object over scene), so the Scene holds
// every override resolved.
#include <celray/scene.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// The object's "lines" (over the scene's style) and "toon" (over the scene's model) blocks.
void readObjectStyles(const ObjectReader& obj, const Scene& scene, SceneObject& object);

// The material block's "lines" and "toon" keys, over its object's (readObjectStyles first).
void readMaterialStyles(const ObjectReader& r, const Scene& scene, const SceneObject& object, Material& material);

// Throws Error("<source>: <where>.toon: ...") when a toon override is set and the scene's preset has no
// general model, or the override breaks the model's rules; for scenes built in code as for files.
void validateToonOverride(const Scene& scene, const ToonModel& model, const std::string& where);

}  // namespace celray
