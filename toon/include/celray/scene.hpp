#pragma once
// A scene as both back ends consume it. Loaded from a JSON scene file or built around a bare mesh.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/image_output.hpp>
#include <celray/lights.hpp>
#include <celray/lines.hpp>
#include <celray/material.hpp>
#include <celray/toon_preset.hpp>
#include <celray/camera.hpp>
#include <celray/mesh.hpp>

namespace celray {

struct ImageSettings {
    int width = 1280;
    int height = 720;
    glm::vec3 background{0.0f};
    int samples = 1;  // per pixel along each axis: samples*samples stratified sub-pixel rays
    // Output (celray/image_output.hpp): coverage alpha over a transparent background (the colour is
    // then premultiplied, `background` is not composited), the output colour space, and the
    // reconstruction filter of the samples.
    bool alpha = false;
    ColorSpace colorSpace = ColorSpace::Raw;
    PixelFilter filter;
    // The render passes to write when a render is asked for them (celray render --aov FILE.exr),
    // by name (aov_passes.hpp); empty: all of them.
    std::vector<std::string> aovs;
};

// The keys of the "image" block (parameter_table.hpp); the ranges are validateImageSettings's
// (scene_validation.hpp, which also bounds the memory a size needs).
inline constexpr std::array<Field<ImageSettings>, 8> kImageFields = {
    fields::integer("width", &ImageSettings::width, between(1, 32768), "the output image's width", "pixels"),
    fields::integer("height", &ImageSettings::height, between(1, 32768), "the output image's height", "pixels"),
    fields::color("background", &ImageSettings::background, anyFinite(), "the colour where no surface is (not composited with alpha)"),
    fields::integer("samples", &ImageSettings::samples, between(1, 16), "samples x samples stratified rays per pixel"),
    fields::flag("alpha", &ImageSettings::alpha, "coverage alpha over a transparent background (the colour premultiplied)"),
    fields::choice<&ImageSettings::colorSpace>("colorSpace", kColorSpaceNames, "raw: values as computed (the seed's); srgb: linear values, 8-bit outputs sRGB-encoded"),
    fields::custom<ImageSettings>("filter", FieldType::Block, "the reconstruction filter: {type, width} (image.filter.*)"),
    fields::custom<ImageSettings>("aovs", FieldType::List, "the render passes to write, by name (all when not given)"),
};

struct SceneObject {
    std::shared_ptr<const TriangleMesh> mesh;
    glm::mat4 model{1.0f};
    Material material;
    // Per material slot of the mesh (TriangleMesh::materialSlots): slot i uses materials[i]. Empty:
    // `material` for every slot. A scene file's "materials" also sets `material` to its first entry.
    std::vector<Material> materials;
    // The object's own line style (its "lines" block merged over the scene's); unset: the scene's.
    std::optional<LineStyle> lines;
    // The object's own general toon model (its "toon" block merged over the scene's model: the
    // keys kToonOverrideKeys lists, toon_model.hpp); unset: the scene's. A material's own wins over it.
    std::optional<ToonModel> toon;
    // What outputs that name objects (Cryptomatte) call it; empty: "object<index>". Last, so
    // aggregate initialisation {mesh, model, material} keeps working.
    std::string name;

    // Validation (validateScene) refuses a slot beyond a non-empty list; unchecked, one beyond it
    // falls back to `material`.
    const Material& materialFor(std::uint32_t slot) const { return slot < materials.size() ? materials[slot] : material; }
    // Whether the triangles can differ in material: the back ends' per-slot paths, else one material.
    bool hasMaterialSlots() const { return materials.size() > 1 && mesh && !mesh->materialSlots.empty(); }
    // The material the back ends shade triangles of this slot with (materialFor(0) throughout
    // when the object has no slots).
    const Material& surfaceMaterial(std::uint32_t slot) const { return hasMaterialSlots() ? materialFor(slot) : materialFor(0); }
    // How many slots can differ in their styles: materials.size() with slots, else 1.
    std::uint32_t styleSlots() const { return hasMaterialSlots() ? std::uint32_t(materials.size()) : 1u; }
};

// The most bounces a scene may ask for (Scene::maxDepth): a glass sphere's paths double with
// each bounce, so the bound keeps a pixel's rays bounded too.
constexpr int kMaxTraceDepth = 16;

struct Scene {
    std::string source;  // the scene or mesh file, for messages
    ImageSettings image;
    Camera camera;
    // The key light first (it drives the toon bands; the seed's one light), then the fill lights,
    // each adding its own term (toon/shading/fill_light.hpp). Never empty (validateLights).
    std::vector<Light> lights = std::vector<Light>(1);
    ToonPreset toon;
    bool shadows = false;
    // Mirror and glass bounces per path (trace only): a surface met with no bounce left shows its
    // own toon colour. "maxDepth" in the scene file.
    int maxDepth = 4;
    LineStyle lines;  // the default style of every object without its own
    std::vector<SceneObject> objects;

    // The line style and the general toon model of slot `slot` of `object`: the material's own,
    // else the object's, else the scene's (the model: null when the preset has none).
    const LineStyle& lineStyleOf(const SceneObject& object, std::uint32_t slot) const {
        const Material& m = object.surfaceMaterial(slot);
        return m.lines ? *m.lines : object.lines ? *object.lines : lines;
    }
    const ToonModel* toonModelOf(const SceneObject& object, std::uint32_t slot) const {
        const Material& m = object.surfaceMaterial(slot);
        return m.toon ? &*m.toon : object.toon ? &*object.toon : toon.model ? &*toon.model : nullptr;
    }
    // Whether some object or material has a toon model of its own.
    bool anyToonOverrides() const {
        for (const SceneObject& object : objects) {
            if (object.toon) return true;
            if (object.material.toon) return true;
            for (const Material& m : object.materials)
                if (m.toon) return true;
        }
        return false;
    }

    Light& keyLight() { return lights.front(); }
    const Light& keyLight() const { return lights.front(); }
    std::size_t fillLightCount() const { return lights.empty() ? 0 : lights.size() - 1; }
};

}  // namespace celray
