#include "toon/scene/scene_lights.hpp"

#include <string>
#include <vector>

#include "toon/scene/field_reader.hpp"

namespace celray {

LightEntry readLightEntry(const ObjectReader& r) {
    LightEntry e;
    Light& l = e.light;
    if (!r.has("type")) r.fail(r.join("type"), "missing: \"point\", \"directional\" or \"spot\"");
    readField(r, fieldOf(kLightFields, "type"), l);
    const std::string type = kLightTypeNames[int(l.type)];
    if (l.positioned() && !r.has("position")) r.fail(r.join("position"), "missing: a " + type + " light needs a position [x, y, z]");
    if (!l.positioned() && r.has("position")) r.fail(r.join("position"), "a directional light has no position (give \"direction\")");
    if (l.aimed() && !r.has("direction")) r.fail(r.join("direction"), "missing: a " + type + " light needs a direction [x, y, z]");
    if (!l.aimed() && r.has("direction")) r.fail(r.join("direction"), "a point light shines every way (no \"direction\"; use type \"spot\")");
    if (l.type != LightType::Spot) {
        for (const char* key : {"innerAngle", "outerAngle"})
            if (r.has(key)) r.fail(r.join(key), "only a spot light has a cone");
    }
    readFields(r, kLightFields, l);
    e.givesAmbient = r.has("ambientStrength");
    if (r.has("key")) r.boolean("key", e.key.emplace());
    if (r.has("shadows")) r.boolean("shadows", l.shadows.emplace());
    r.rejectUnknownKeys(fieldKeys(kLightFields));
    validateLight(l, r.source(), r.path());
    return e;
}

void readLights(const ObjectReader& top, Scene& scene) {
    if (top.has("light")) top.fail("lights", "give either \"light\" (the seed's one light) or \"lights\" (a list), not both");
    const json& list = top.at("lights");
    if (!list.is_array() || list.empty()) top.fail("lights", "expected a non-empty array of lights, got " + ObjectReader::describe(list));
    if (list.size() > std::size_t(kMaxLights))
        top.fail("lights", std::to_string(list.size()) + " lights; celray draws at most " + std::to_string(kMaxLights));
    std::vector<LightEntry> entries;
    std::vector<std::string> paths;
    for (std::size_t k = 0; k < list.size(); ++k) {
        paths.push_back("lights[" + std::to_string(k) + "]");
        entries.push_back(readLightEntry(ObjectReader(list[k], paths.back(), top.source())));
    }
    // The key: the one entry that says "key": true, else the first that does not say false.
    std::size_t key = entries.size();
    for (std::size_t k = 0; k < entries.size(); ++k) {
        if (!entries[k].key.value_or(false)) continue;
        if (key != entries.size())
            top.fail(paths[k] + ".key", "two key lights (" + paths[key] + " is one); only one light drives the bands");
        key = k;
    }
    for (std::size_t k = 0; k < entries.size() && key == entries.size(); ++k)
        if (!entries[k].key.has_value()) key = k;
    if (key == entries.size()) top.fail("lights", "every light says \"key\": false; one light must drive the bands");

    scene.lights.clear();
    scene.lights.push_back(entries[key].light);
    // The key light is the seed's `light`: a directional key's seed lightPosition has always been
    // the unit vector towards it, so the key keeps its direction normalised (its images stay
    // bit for bit what they were).
    Light& k = scene.lights.front();
    if (k.type == LightType::Directional) k.direction = glm::normalize(k.direction);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (i == key) continue;
        if (entries[i].givesAmbient)
            top.fail(paths[i] + ".ambientStrength", "applies to the key light only (the seed's ambient term)");
        scene.lights.push_back(entries[i].light);
    }
}

}  // namespace celray
