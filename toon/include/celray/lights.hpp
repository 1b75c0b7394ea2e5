#pragma once
// The lights of a scene: one Light type for every light, Scene::lights with the key light first.
// The key light drives the toon bands (the seed's one light, its intensity and a spot's cone
// scaling the band intensity: toon/shading/key_light.hpp); every other light is a fill light,
// which adds a term of its own after the key light's toon colour (toon/shading/fill_light.hpp).
// A scene file's "lights" list and the seed's one "light" block both become this list.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/parameter_table.hpp>

namespace celray {

enum class LightType { Point, Directional, Spot };

// Both back ends draw at most this many lights (the key light and its fill lights together): the
// raster program holds the fill lights in fixed uniform arrays of kMaxLights - 1.
constexpr int kMaxLights = 8;

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{3.0f, 4.0f, 5.0f};   // world space: point and spot lights
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world space, the way the light travels: directional and spot
    glm::vec3 color{1.0f};
    // With intensity 1 and no cone the key light is the seed's own (its computation runs untouched).
    float intensity = 1.0f;    // not negative
    float innerAngle = 0.0f;   // degrees from the spot's axis: full light inside
    float outerAngle = 30.0f;  // degrees: no light outside, a smooth falloff between
    // The seed's ambientStrength uniform: read on the key light only.
    float ambientStrength = 0.1f;
    std::optional<bool> shadows;  // unset: the scene's "shadows"

    bool castsShadows(bool sceneShadows) const { return shadows.value_or(sceneShadows); }
    bool positioned() const { return type != LightType::Directional; }  // uses position
    bool aimed() const { return type != LightType::Point; }             // uses direction

    // The seed's lightPosition uniform: world space, w = 1 a point (a spot's position), w = 0 the
    // direction towards the light (exactly -direction, so the conversion back is exact).
    glm::vec4 seedPosition() const { return positioned() ? glm::vec4(position, 1.0f) : glm::vec4(-direction, 0.0f); }
    // From that uniform: w = 0 makes a directional light shining from xyz (direction = -xyz); any
    // other w moves the light to xyz (a directional light becomes a point, a spot stays a spot).
    // The other values stay. (A scene file's "light" block allows w = 0 or 1 only.)
    void setSeedPosition(const glm::vec4& lightPosition) {
        if (lightPosition.w == 0.0f) {
            type = LightType::Directional;
            direction = -glm::vec3(lightPosition);
        } else {
            if (type == LightType::Directional) type = LightType::Point;
            position = glm::vec3(lightPosition);
        }
    }
};

inline constexpr const char* kLightTypeNames[] = {"point", "directional", "spot"};

// A "lights" entry's keys (parameter_table.hpp), in the order its reader reads them. The reader
// checks which keys a type needs or forbids; validateLight checks the ranges and the rules that
// join two fields (inner below outer, a direction not zero, a position within reach).
inline constexpr std::array<Field<Light>, 10> kLightFields = {
    fields::choice<&Light::type>("type", kLightTypeNames, "required: a point, a direction (the sun) or a spot's cone"),
    fields::vec3("position", &Light::position, anyFinite(), "world space; required for point and spot lights, none for a directional one"),
    fields::vec3("direction", &Light::direction, anyFinite(),
                 "world space, the way the light travels (not the way to it), not zero; required for directional and spot lights"),
    fields::color("color", &Light::color, atLeast(0), "the light's colour"),
    fields::number("intensity", &Light::intensity, atLeast(0), "a fill light's scales its colour, the key light's the band intensity"),
    fields::number("innerAngle", &Light::innerAngle, between(0, 90), "spot only: full light inside this angle from the axis", "degrees"),
    fields::number("outerAngle", &Light::outerAngle, between(0, 90),
                   "spot only: no light outside this angle, a smooth falloff from innerAngle (which must be smaller)", "degrees"),
    fields::number("ambientStrength", &Light::ambientStrength, anyFinite(), "the key light only: the seed's ambientStrength uniform (declared, unused)"),
    fields::custom<Light>("key", FieldType::Bool, "true on one entry makes it the key light, the one that drives the toon bands (default: the first entry not saying false)"),
    fields::custom<Light>("shadows", FieldType::Bool, "whether this light's shadow rays are traced (default: the scene's \"shadows\")"),
};

const char* lightTypeName(LightType type);

// One light's values within the scene file's limits: position finite (and within
// kMaxViewCoordinate) where used, a finite non-zero direction where used, colour finite and not
// negative, intensity finite and not negative, a spot's 0 <= innerAngle < outerAngle <= 90.
// `where` names it ("lights[1]"). Throws Error("<source>: <where>.<field>: <what>").
void validateLight(const Light& light, const std::string& source, const std::string& where);

// The list: one light at least (the first is the key light), at most kMaxLights, each valid.
void validateLights(const std::vector<Light>& lights, const std::string& source);

}  // namespace celray
