#pragma once
// Private to toon/scene: the scene file's "lights" list (scenes/README.md documents it).
#include <optional>

#include <celray/scene.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// One entry of the list as read, before the list decides which is the key light.
struct LightEntry {
    Light light;
    bool givesAmbient = false;   // "ambientStrength" given: allowed on the key light only
    std::optional<bool> key;     // unset: the first entry that does not say false is the key
};

// One entry of the list: its keys and their types, then the Light's own rules (validateLight)
// under the entry's path.
LightEntry readLightEntry(const ObjectReader& r);

// Reads top-level "lights" into scene.lights, the key light first, the others in file order.
void readLights(const ObjectReader& top, Scene& scene);

}  // namespace celray
