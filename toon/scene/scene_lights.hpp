#pragma once
// Private to toon/scene: the scene file's "lights" list (scenes/README.md documents it).
#include <celray/scene.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// One entry of the list, with the checks every entry gets (the key light's come with the list).
LightEntry readLightEntry(const ObjectReader& r);

// Reads top-level "lights" into scene.light (the key light) and scene.fillLights (the others).
void readLights(const ObjectReader& top, Scene& scene);

}  // namespace celray
