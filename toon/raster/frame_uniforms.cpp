#include "toon/raster/frame_uniforms.hpp"

#include "toon/raster/fill_light_uniforms.hpp"
#include "toon/raster/key_light_uniforms.hpp"
#include "toon/raster/toon_model_uniforms.hpp"

namespace celray::raster {

void setSceneUniforms(const UniformWriter& u, const Scene& scene) {
    const int w = scene.image.width, h = scene.image.height;
    u.set("viewMatrix", scene.camera.view());
    u.set("projectionMatrix", scene.camera.projection(w, h));
    u.set("lightPosition", scene.keyLight().seedPosition());
    u.set("lightColor", scene.keyLight().color);
    u.set("ambientStrength", scene.keyLight().ambientStrength);
    const ToonPreset& toon = scene.toon;
    // The seed's numbers are uniforms under their keys (the table in celray/toon_preset.hpp).
    for (const Field<ToonPreset>& f : kToonPresetFields)
        if (f.number) u.set(f.key, toon.*f.number);
    u.set("pointLighting", toon.lighting == LightingMode::Point ? 1 : 0);
    u.set("silhouetteThreshold", silhouetteCutoff(toon));  // -1 when the N.V line is off
    u.set("grazingFlat", toon.grazingFlat ? 1 : 0);
    u.set("parallelView", scene.camera.parallel() ? 1 : 0);
    forEachFillLightUniform(scene, [&](const std::string& name, const auto& value) { u.set(name.c_str(), value); });
    forEachKeyLightUniform(scene, [&](const std::string& name, const auto& value) { u.set(name.c_str(), value); });
    setToonModelUniforms(u, toon);
}

}  // namespace celray::raster
