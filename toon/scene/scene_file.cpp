#include <celray/scene_file.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/toon_ramp.hpp>
#include "toon/base/input_file.hpp"
#include "toon/scene/gltf_scene.hpp"
#include "toon/scene/field_reader.hpp"
#include "toon/scene/object_reader.hpp"
#include "toon/scene/image_output_keys.hpp"
#include "toon/scene/scene_aovs.hpp"
#include "toon/scene/scene_json.hpp"
#include "toon/scene/scene_lights.hpp"
#include "toon/scene/scene_lines.hpp"
#include "toon/scene/scene_overrides.hpp"
#include "toon/scene/scene_toon.hpp"
#include "toon/base/timing.hpp"
#include "toon/base/paths.hpp"
#include "toon/shading/field_check.hpp"
#include "toon/shading/material_fields.hpp"

namespace celray {

namespace {

using nlohmann::json;

void readImage(const ObjectReader& r, ImageSettings& image) {
    readImageOutput(r, image);
    if (r.has("aovs")) readAovNames(r, image.aovs);
    r.rejectUnknownKeys(fieldKeys(kImageFields));
}

void readCamera(const ObjectReader& r, Camera& camera) {
    r.vec3("eye", camera.eye);
    r.vec3("target", camera.target);
    r.vec3("up", camera.up);
    r.number("fovy", camera.fovy);
    r.number("near", camera.near);
    r.number("far", camera.far);
    r.integer("turntable", camera.turntable);
    if (r.has("type")) {
        std::string type;
        r.string("type", type);
        if (type == "perspective") camera.type = CameraType::Perspective;
        else if (type == "orthographic") camera.type = CameraType::Orthographic;
        else r.fail(r.join("type"), "'" + echoed(type) + "': expected perspective or orthographic");
    }
    r.number("size", camera.size);
    r.rejectUnknownKeys({"eye", "target", "up", "fovy", "near", "far", "type", "size", "turntable"});
}

// The seed's one light, its three uniforms (lightPosition with its w), as the key light.
void readLight(const ObjectReader& r, Light& light) {
    if (r.has("position")) {
        const auto p = r.numbers("position", 3, 4);
        const float w = p.size() == 4 ? p[3] : 1.0f;
        if (w != 0.0f && w != 1.0f) r.fail(r.join("position"), "w must be 1 (a point) or 0 (a direction)");
        light.setSeedPosition(glm::vec4(p[0], p[1], p[2], w));
    }
    r.vec3("color", light.color);
    r.number("ambientStrength", light.ambientStrength);
    r.rejectUnknownKeys({"position", "color", "ambientStrength"});
}

bool parseTextureWrap(const json& value, TextureWrap& out) {
    if (!value.is_string()) return false;
    const std::string name = value.get<std::string>();
    if (name == "repeat") out = TextureWrap::Repeat;
    else if (name == "clamp") out = TextureWrap::Clamp;
    else if (name == "mirror") out = TextureWrap::Mirror;
    else return false;
    return true;
}

// "texture": an image file, relative to the scene file; "textureWrap": one mode for both
// directions or [s, t]; "textureFilter": "trilinear" or "anisotropic", and with "anisotropic"
// "textureMaxAnisotropy" (1 to 16). The file is opened when a render starts (both back ends, one error).
void readTexture(const ObjectReader& r, TextureRef& texture) {
    std::string file;
    r.string("texture", file);
    if (file.empty()) r.fail(r.join("texture"), "expected the name of an image file, got an empty string");
    const std::filesystem::path path(file);
    texture.path = path.is_absolute() ? file : (std::filesystem::path(r.source()).parent_path() / path).lexically_normal().string();
    if (r.has("textureFilter")) {
        std::string filter;
        r.string("textureFilter", filter);
        if (filter == "trilinear") texture.filter = TextureFilter::Trilinear;
        else if (filter == "anisotropic") texture.filter = TextureFilter::Anisotropic;
        else r.fail(r.join("textureFilter"), "expected \"trilinear\" or \"anisotropic\", got \"" + echoed(filter) + "\"");
    }
    if (r.has("textureMaxAnisotropy")) {
        if (texture.filter != TextureFilter::Anisotropic)
            r.fail(r.join("textureMaxAnisotropy"), "needs \"textureFilter\": \"anisotropic\"");
        r.integer("textureMaxAnisotropy", texture.maxAnisotropy);
        if (texture.maxAnisotropy < 1 || texture.maxAnisotropy > 16)
            r.fail(r.join("textureMaxAnisotropy"), "must be from 1 to 16, got " + std::to_string(texture.maxAnisotropy));
    }
    if (!r.has("textureWrap")) return;
    const json& wrap = r.at("textureWrap");
    const bool ok = wrap.is_array() ? wrap.size() == 2 && parseTextureWrap(wrap[0], texture.wrapS) && parseTextureWrap(wrap[1], texture.wrapT)
                                    : parseTextureWrap(wrap, texture.wrapS);
    if (!ok)
        r.fail(r.join("textureWrap"), "expected \"repeat\", \"clamp\" or \"mirror\", or an array [s, t] of two of them, got " +
                                          ObjectReader::describe(wrap));
    if (!wrap.is_array()) texture.wrapT = texture.wrapS;
}

// material.glass: {"ior": 1.5, "tint": [r, g, b]}; the block turns the glass on.
void readGlass(const ObjectReader& r, Glass& glass) {
    glass.enabled = true;
    readFields(r, kGlassFields, glass);
    checkFields(kGlassFields, glass, r.source(), r.path());
    r.rejectUnknownKeys(fieldKeys(kGlassFields));
}

// `scene` and `object` give the styles the material's own "lines" and "toon" blocks override.
void readMaterial(const ObjectReader& r, const Scene& scene, const SceneObject& object, Material& m) {
    readFields(r, kMaterialFields, m);
    readFields(r, kTracedMaterialFields, m);
    checkFields(kTracedMaterialFields, m, r.source(), r.path());
    if (r.has("glass")) readGlass(ObjectReader(r.at("glass"), r.join("glass"), r.source()), m.glass);
    readMaterialStyles(r, scene, object, m);
    // Both back ends blend by it: a share of the light, in [0, 1] (the field table's range).
    if (!(m.opacity >= 0.0f && m.opacity <= 1.0f))
        r.fail(r.join("opacity"), "must be between 0 (invisible) and 1 (opaque), got " + r.at("opacity").dump());
    if (r.has("texture")) readTexture(r, m.diffuseTexture);
    else if (r.has("textureWrap")) r.fail(r.join("textureWrap"), "needs \"texture\" (the image it wraps)");
    else
        for (const char* key : {"textureFilter", "textureMaxAnisotropy"})
            if (r.has(key)) r.fail(r.join(key), "needs \"texture\" (the image it filters)");
    std::vector<std::string> known = fieldKeys(kMaterialFields);
    for (const std::string& key : fieldKeys(kTracedMaterialFields)) known.push_back(key);
    known.insert(known.end(), {"texture", "textureWrap", "textureFilter", "textureMaxAnisotropy", "lines", "toon"});
    r.rejectUnknownKeys(known);
}

std::string affineRowText(const std::vector<float>& m) {
    std::ostringstream out;
    out << m[3] << " " << m[7] << " " << m[11] << " " << m[15];
    return out.str();
}

// "materials": [{...}, ...], one material per mesh slot, each read as "material" is.
void readMaterials(const ObjectReader& obj, const Scene& scene, SceneObject& object) {
    const json& list = obj.at("materials");
    if (!list.is_array() || list.empty())
        obj.fail(obj.join("materials"), "expected a non-empty array of materials (one per slot), got " + ObjectReader::describe(list));
    for (std::size_t k = 0; k < list.size(); ++k) {
        Material m;
        readMaterial(ObjectReader(list[k], obj.join("materials") + "[" + std::to_string(k) + "]", obj.source()), scene, object, m);
        object.materials.push_back(m);
    }
    object.material = object.materials.front();  // what readers of the one material see
}

// model = matrix * translate * rotate * scale, so the convenience keys compose after a given matrix.
glm::mat4 readModelMatrix(const ObjectReader& r) {
    glm::mat4 model(1.0f);
    if (r.has("matrix")) {
        const auto m = r.numbers("matrix", 16, 16);
        model = glm::make_mat4(m.data());  // column-major, as GLM and GLSL store it
        // The tracer bakes model * (p, 1) without dividing by w, the raster divides: a projective
        // model matrix would draw two different pictures, so neither draws one.
        if (m[3] != 0.0f || m[7] != 0.0f || m[11] != 0.0f || m[15] != 1.0f)
            r.fail(r.join("matrix"), "the bottom row (elements 3, 7, 11, 15) is " + affineRowText(m) +
                                         "; celray draws affine transforms only, whose bottom row is 0 0 0 1");
    }
    if (r.has("translate")) {
        const auto t = r.numbers("translate", 3, 3);
        model = glm::translate(model, glm::vec3(t[0], t[1], t[2]));
    }
    if (r.has("rotate")) {
        const auto a = r.numbers("rotate", 4, 4);  // [degrees, axis x, y, z]
        const glm::vec3 axis(a[1], a[2], a[3]);
        if (glm::length(axis) == 0.0f) r.fail(r.join("rotate"), "the rotation axis is the zero vector");
        model = glm::rotate(model, glm::radians(a[0]), glm::normalize(axis));
    }
    if (r.has("scale")) {
        const json& s = r.at("scale");
        glm::vec3 scale;
        if (s.is_number()) {
            float uniform = 0.0f;
            if (!ObjectReader::toFloat(s, uniform)) r.fail(r.join("scale"), "must be finite and within float range");
            scale = glm::vec3(uniform);
        } else {
            const auto v = r.numbers("scale", 3, 3);
            scale = glm::vec3(v[0], v[1], v[2]);
        }
        if (!(std::isfinite(scale.x) && std::isfinite(scale.y) && std::isfinite(scale.z)) || scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f)
            r.fail(r.join("scale"), "must be finite and non-zero");
        // Each factor non-zero, yet their product (the object's volume) can underflow float.
        if (scale.x * scale.y * scale.z == 0.0f) r.fail(r.join("scale"), "is too small: the product of its factors underflows float");
        model = glm::scale(model, scale);
    }
    // Relative to the columns' lengths, in double: a uniform scale of 1e-5 (det 1e-15) is as
    // invertible as a scale of 1, while two nearly parallel columns are not.
    const glm::dmat3 linear(model);
    const double det = glm::determinant(linear);
    const double size = glm::length(linear[0]) * glm::length(linear[1]) * glm::length(linear[2]);
    if (!std::isfinite(det) || !(std::fabs(det) > 1e-9 * size)) r.fail(r.join("matrix"), "the model matrix is singular");
    return model;
}

// Keys the seed's phong.frag declares as uniforms but never reads (and no preset reads: presets
// change numbers, not the computation). The seed's opacity is not one of them: both back ends
// blend it (its phong.frag declares it; celray composites what its alpha would let through). Accepted, since a scene written for the seed sets them; the
// command line's --verbose names the ones a file set. Called after the reads, so the types are right.
std::vector<std::string> ignoredKeys(const json& root, bool lightColorRead) {
    std::vector<std::string> out;
    const auto collect = [&out](const json& object, const std::string& path, std::initializer_list<const char*> keys) {
        for (const char* key : keys)
            if (object.contains(key)) out.push_back(path + "." + key);
    };
    // The general toon model (toon_model.hpp) reads the light's colour.
    if (root.contains("light")) collect(root.at("light"), "light", lightColorRead ? std::initializer_list<const char*>{"ambientStrength"}
                                                                                  : std::initializer_list<const char*>{"color", "ambientStrength"});
    const json& objects = root.at("objects");
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string path = "objects[" + std::to_string(i) + "].material";
        if (objects[i].contains("material")) collect(objects[i].at("material"), path, {"specularColor", "emissionColor"});
        if (!objects[i].contains("materials")) continue;
        const json& list = objects[i].at("materials");
        for (std::size_t k = 0; k < list.size(); ++k)
            collect(list[k], path + "s[" + std::to_string(k) + "]", {"specularColor", "emissionColor"});
    }
    return out;
}

}  // namespace

SceneDescription parseSceneDescription(const std::string& jsonText, const std::string& source) {
    const json root = parseSceneJson(jsonText, source);
    if (!root.is_object()) throw fileError(source, "expected a JSON object at the top level (a scene), got " + ObjectReader::typeName(root));
    SceneDescription out;
    Scene& scene = out.scene;
    scene.source = source;
    const ObjectReader top(root, "", source);
    if (top.has("image")) readImage(ObjectReader(top.at("image"), "image", source), scene.image);
    if (top.has("camera")) readCamera(ObjectReader(top.at("camera"), "camera", source), scene.camera);
    if (top.has("light")) readLight(ObjectReader(top.at("light"), "light", source), scene.keyLight());
    if (top.has("lights")) readLights(top, scene);
    if (top.has("toon")) readToon(ObjectReader(top.at("toon"), "toon", source), scene.toon, ToonStart::FromPreset);
    top.boolean("shadows", scene.shadows);
    if (top.has("maxDepth")) {
        top.integer("maxDepth", scene.maxDepth);
        if (scene.maxDepth < 0 || scene.maxDepth > kMaxTraceDepth)
            top.fail("maxDepth", "expected bounces from 0 to " + std::to_string(kMaxTraceDepth) + ", got " + ObjectReader::describe(top.at("maxDepth")));
    }
    if (scene.toon.featureLines) scene.lines.kinds = scene.toon.lineKinds;  // a lines block without "kinds" keeps the preset's
    if (top.has("lines")) readLineStyle(top.at("lines"), "lines", source, scene.lines, true);
    else if (scene.toon.featureLines) scene.lines.enabled = true;  // a preset with lines (cel)
    if (!top.has("objects")) top.fail("objects", "missing: a scene needs at least one object");
    const json& objects = top.at("objects");
    if (!objects.is_array() || objects.empty()) top.fail("objects", "expected a non-empty array of objects");

    const std::filesystem::path folder = std::filesystem::path(source).parent_path();
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const ObjectReader obj(objects[i], "objects[" + std::to_string(i) + "]", source);
        std::string mesh;
        obj.string("mesh", mesh);
        if (mesh.empty()) obj.fail(obj.join("mesh"), "missing: each object names a mesh file");
        SceneObject object;
        obj.string("name", object.name);
        object.model = readModelMatrix(obj);
        if (obj.has("material") && obj.has("materials"))
            obj.fail(obj.join("materials"), "give either \"material\" (one for the whole mesh) or \"materials\" (one per slot), not both");
        readObjectStyles(obj, scene, object);  // before the materials, whose own blocks override the object's
        if (obj.has("material")) readMaterial(ObjectReader(obj.at("material"), obj.join("material"), source), scene, object, object.material);
        if (obj.has("materials")) readMaterials(obj, scene, object);
        bool flip = false;
        obj.boolean("flipNormals", flip);
        std::optional<bool> weld;
        if (obj.has("weld")) obj.boolean("weld", weld.emplace());
        std::optional<float> smoothAngle;
        if (obj.has("smoothAngle")) {
            obj.number("smoothAngle", smoothAngle.emplace());
            if (!(*smoothAngle >= 0.0f && *smoothAngle <= 180.0f))
                obj.fail(obj.join("smoothAngle"), "expected degrees from 0 to 180, got " + ObjectReader::describe(obj.at("smoothAngle")));
        }
        int smoothNormals = 0;
        if (obj.has("smoothNormals")) {
            obj.integer("smoothNormals", smoothNormals);
            if (smoothNormals < 0 || smoothNormals > kMaxNormalSmoothingSteps)
                obj.fail(obj.join("smoothNormals"), "expected steps from 0 to " + std::to_string(kMaxNormalSmoothingSteps) + ", got " +
                                                        ObjectReader::describe(obj.at("smoothNormals")));
        }
        std::string animation;
        if (obj.has("animation")) {
            obj.string("animation", animation);
            if (animation.empty()) obj.fail(obj.join("animation"), "expected the name of an animation of the glTF file");
        }
        obj.rejectUnknownKeys({"name", "mesh", "matrix", "translate", "rotate", "scale", "material", "materials", "flipNormals", "weld",
                               "smoothAngle", "smoothNormals", "lines", "toon", "animation"});
        out.animations.push_back(animation);
        out.smoothNormals.push_back(smoothNormals);
        out.weld.push_back(weld);
        out.smoothAngle.push_back(smoothAngle);
        const std::filesystem::path meshPath(mesh);
        out.meshPaths.push_back(meshPath.is_absolute() ? mesh : (folder / meshPath).lexically_normal().string());
        out.flipNormals.push_back(flip);
        out.materialGiven.push_back(obj.has("material") || obj.has("materials"));
        scene.objects.push_back(std::move(object));
    }
    if (top.has("fps")) {
        float fps = 0.0f;
        top.number("fps", fps);
        out.fps = fps;
        if (!(fps >= 0.001f && fps <= 100000.0f))
            top.fail("fps", "expected frames a second of the glTF animations, 0.001 to 100000, got " + ObjectReader::describe(top.at("fps")));
    }
    top.rejectUnknownKeys({"image", "camera", "light", "lights", "toon", "shadows", "maxDepth", "lines", "objects", "fps"});
    out.ignoredKeys = ignoredKeys(root, scene.toon.model.has_value());
    return out;
}

namespace {
void applySizeOverride(Scene& scene, const SceneLoadOptions& options) {
    if (options.width > 0) scene.image.width = options.width;
    if (options.height > 0) scene.image.height = options.height;
}

}  // namespace

LoadedScene loadSceneFile(const std::string& path, const SceneLoadOptions& options) {
    if (isGltfFile(path)) return loadGltfScene(path, options);
    if (!options.cameraName.empty())
        throw fileError(path, "a camera is chosen by name (--camera) in glTF scenes only; this file has no named cameras");
    if (isMeshFile(path)) {
        if (!options.animationName.empty())
            throw fileError(path, "an animation is chosen by name (--animation) in glTF files and scenes with glTF meshes only; this file has no animations");
        SceneDescription description;
        description.scene.source = path;
        applySizeOverride(description.scene, options);
        description.scene.objects.emplace_back();
        description.meshPaths.push_back(path);
        description.flipNormals.push_back(false);
        LoadedScene loaded = loadSceneMeshes(std::move(description), options);
        // A bare mesh has no camera, light or background of its own: the framing rule picks the
        // first two (<celray/framing.hpp>), and a light neutral background keeps the black outline
        // and every band visible against it.
        loaded.scene.image.background = kBareMeshBackground;
        loaded.scene.camera.fovy = 45.0f;
        frameScene(loaded.scene);
        placeLightBehindEye(loaded.scene);
        return loaded;
    }
    if (lowerExtension(path) != ".json")
        throw fileError(path, "unknown file type \"" + lowerExtension(path) +
                                  "\" (celray reads scene files .json and .gltf/.glb, and meshes .obj, .ply, .off, .stl)");
    const auto start = std::chrono::steady_clock::now();
    SceneDescription description = parseSceneDescription(readTextFile(path, "scene"), path);
    // The ramp is loaded data: read once here, before the meshes (a bad file is the first error).
    if (description.scene.toon.model) loadToonRamp(*description.scene.toon.model);
    applySizeOverride(description.scene, options);
    const double parseSeconds = secondsSince(start);
    LoadedScene loaded = loadSceneMeshes(std::move(description), options);
    if (!options.animationName.empty() && !loaded.animation)
        throw fileError(path, "an animation is chosen by name (--animation), but no object's mesh is a glTF file with animations");
    loaded.loadSeconds += parseSeconds;
    return loaded;
}

Scene loadScene(const std::string& path, const SceneLoadOptions& options) { return loadSceneFile(path, options).scene; }

}  // namespace celray
