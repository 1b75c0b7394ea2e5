#include "toon/scene/scene_overrides.hpp"

#include <iterator>
#include <string>
#include <vector>

#include <celray/error.hpp>
#include "toon/scene/scene_lines.hpp"
#include "toon/scene/scene_toon_model.hpp"

namespace celray {

namespace {

// `base` is the model the block overrides (the scene's, or the object's own for a material).
ToonModel readToonOverride(const ObjectReader& owner, const Scene& scene, const ToonModel* base) {
    const std::string path = owner.join("toon");
    if (!base)
        owner.fail(path, "a toon override needs a preset with the general toon model (cel, soft); this scene's is \"" +
                             echoed(scene.toon.name) + "\"");
    const ObjectReader r(owner.at("toon"), path, owner.source());
    // Before reading: a key the model has but an override may not set (ramp, ao) is named as unknown here.
    r.rejectUnknownKeys(std::vector<std::string>(std::begin(kToonOverrideKeys), std::end(kToonOverrideKeys)));
    ToonPreset merged;
    merged.model = *base;
    readToonModel(r, merged);  // validates the merged model, naming this block
    return *merged.model;
}

}  // namespace

void readObjectStyles(const ObjectReader& obj, const Scene& scene, SceneObject& object) {
    if (obj.has("lines")) {
        LineStyle style = scene.lines;  // the object's block overrides the scene's style key by key
        readLineStyle(obj.at("lines"), obj.join("lines"), obj.source(), style, true);
        object.lines = style;
    }
    if (obj.has("toon")) object.toon = readToonOverride(obj, scene, scene.toon.model ? &*scene.toon.model : nullptr);
}

void readMaterialStyles(const ObjectReader& r, const Scene& scene, const SceneObject& object, Material& material) {
    if (r.has("lines")) {
        LineStyle style = object.lines ? *object.lines : scene.lines;
        readLineStyle(r.at("lines"), r.join("lines"), r.source(), style, true);
        material.lines = style;
    }
    if (r.has("toon")) {
        const ToonModel* base = object.toon ? &*object.toon : scene.toon.model ? &*scene.toon.model : nullptr;
        material.toon = readToonOverride(r, scene, base);
    }
}

void validateToonOverride(const Scene& scene, const ToonModel& model, const std::string& where) {
    if (!scene.toon.model)
        throw fileError(scene.source, where + ".toon: a toon override needs a preset with the general toon model (cel, soft); this scene's is \"" +
                                          echoed(scene.toon.name) + "\"");
    validateToonModel(model, scene.source, where + ".toon");
    if (usesRamp(model) && model.ramp.empty())
        throw fileError(scene.source, where + ".toon.ramp: the ramp's texels are not read (set a ramp file with setToonRamp, celray/toon_ramp.hpp)");
}

}  // namespace celray
