#pragma once
// The lights of a scene beyond the seed's one `light`: the scene file's "lights" list. The key
// light (the one that drives the toon bands) stays Scene::light, drawn by the seed's code path, its
// intensity and a spot's cone scaling the band intensity (toon/shading/key_light.hpp); every other
// light is a FillLight, which adds a term of its own after the key light's toon colour
// (toon/shading/fill_light.hpp has the rule).
#include <optional>

#include <glm/glm.hpp>

namespace celray {

enum class LightType { Point, Directional, Spot };

// Both back ends draw at most this many lights (the key light and its fill lights together): the
// raster program holds the fill lights in fixed uniform arrays of kMaxLights - 1.
constexpr int kMaxLights = 8;

struct FillLight {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};               // world space: point and spot lights
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world space, the way the light travels: directional and spot
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float innerAngle = 0.0f;   // degrees from the spot's axis: full light inside
    float outerAngle = 30.0f;  // degrees: no light outside, a smooth falloff between
    std::optional<bool> shadows;  // unset: the scene's "shadows"

    bool castsShadows(bool sceneShadows) const { return shadows.value_or(sceneShadows); }
};

const char* lightTypeName(LightType type);

// One entry of a scene file's "lights" list as read, before the list decides which is the key
// light (scene_blocks.hpp reads one alone).
struct LightEntry {
    FillLight light;
    std::optional<float> ambientStrength;  // given: allowed on the key light only
    std::optional<bool> key;               // unset: the first entry that does not say false is the key
};

}  // namespace celray
