#include "toon/scene/gltf_scene.hpp"

#include <chrono>
#include <cmath>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include "toon/base/timing.hpp"
#include "toon/mesh/gltf/gltf_content.hpp"
#include "toon/scene/gltf_placements.hpp"
#include "toon/scene/scene_animation.hpp"

namespace celray {

namespace {

glm::vec3 worldPoint(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }
glm::vec3 worldDirection(const glm::mat4& m, const glm::vec3& d) { return glm::normalize(glm::vec3(m * glm::vec4(d, 0.0f))); }

const GltfCamera* chooseCamera(const GltfContent& content, const std::string& wanted, const std::string& path) {
    if (wanted.empty()) return content.cameras.empty() ? nullptr : &content.cameras.front();
    std::string names;
    for (const GltfCamera& c : content.cameras) {
        if (c.name == wanted) return &c;
        names += (names.empty() ? "\"" : ", \"") + echoed(c.name) + "\"";
    }
    throw fileError(path, "has no camera named \"" + echoed(wanted) + "\"" +
                              (names.empty() ? std::string(" (it has no perspective camera)") : " (its cameras: " + names + ")"));
}

// The scene's centre and the distance from the eye to it, for a look-at target and the light rule.
double distanceToContent(const Scene& scene, const glm::vec3& eye) {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const SceneObject& o : scene.objects)
        for (const glm::vec3& p : o.mesh->positions) {
            const glm::dvec3 w(worldPoint(o.model, p));
            lo = glm::min(lo, w), hi = glm::max(hi, w);
        }
    const double d = glm::length((lo + hi) * 0.5 - glm::dvec3(eye));
    return std::isfinite(d) && d > 1e-6 ? d : 1.0;
}

void placeCamera(Scene& scene, const GltfCamera& c) {
    Camera& camera = scene.camera;
    camera.eye = worldPoint(c.world, glm::vec3(0.0f));
    camera.up = worldDirection(c.world, glm::vec3(0.0f, 1.0f, 0.0f));
    // Only the direction matters to the view; the distance keeps the light rule's scale.
    camera.target = camera.eye + worldDirection(c.world, glm::vec3(0.0f, 0.0f, -1.0f)) * float(distanceToContent(scene, camera.eye));
    camera.fovy = c.yfovDegrees;
    camera.type = c.orthographic ? CameraType::Orthographic : CameraType::Perspective;
    camera.size = 2.0f * c.ymag;  // glTF's ymag is half the view's height
    if (c.zfar > 0.0f) {
        camera.near = c.znear;
        camera.far = c.zfar;
    } else {  // an infinite projection: the far plane just beyond the scene
        fitClipPlanes(scene);
        camera.near = c.znear;
        if (!(camera.far > camera.near)) camera.far = camera.near * 1000.0f;
    }
    // glTF allows an orthographic znear of 0; celray's near plane must be in front of the eye.
    if (c.orthographic && !(camera.near > 0.0f)) camera.near = camera.far * 1e-6f;
}

// The first light is the key light, as before; every other one (up to celray's maximum) is a
// fill light. glTF's intensity is photometric (candela, lux) and has no toon meaning: unused.
Light fillLightOf(const GltfLight& l) {
    Light f;
    f.type = l.type == "directional" ? LightType::Directional : l.type == "spot" ? LightType::Spot : LightType::Point;
    f.position = worldPoint(l.world, glm::vec3(0.0f));
    f.direction = worldDirection(l.world, glm::vec3(0.0f, 0.0f, -1.0f));
    f.color = l.color;
    // glTF allows inner == outer (a hard edge); the smooth falloff needs a band, however thin.
    f.outerAngle = std::fmin(90.0f, glm::degrees(l.outerConeAngle));
    f.innerAngle = std::fmin(glm::degrees(l.innerConeAngle), f.outerAngle * 0.999f);
    return f;
}

}  // namespace

void aimGltfCamera(Scene& scene, const GltfCamera& c, const glm::mat4& world, float distance) {
    Camera& camera = scene.camera;
    camera.eye = worldPoint(world, glm::vec3(0.0f));
    camera.up = worldDirection(world, glm::vec3(0.0f, 1.0f, 0.0f));
    camera.target = camera.eye + worldDirection(world, glm::vec3(0.0f, 0.0f, -1.0f)) * distance;
    if (c.zfar > 0.0f) return;
    fitClipPlanes(scene);
    camera.near = c.znear;
    if (!(camera.far > camera.near)) camera.far = camera.near * 1000.0f;
    if (c.orthographic && !(camera.near > 0.0f)) camera.near = camera.far * 1e-6f;
}

void placeGltfLights(Scene& scene, const std::vector<GltfLight>& lights, const std::string& source, std::vector<std::string>* warnings) {
    const GltfLight& l = lights.front();
    if (warnings && lights.size() > std::size_t(kMaxLights))
        warnings->push_back(source + ": " + std::to_string(lights.size()) + " lights, only the first " + std::to_string(kMaxLights) + " are used");
    scene.lights.resize(1);
    if (l.type == "directional") {
        // celray's direction light is given as the direction towards it, as the seed's shader reads it.
        scene.keyLight().type = LightType::Directional;
        scene.keyLight().direction = worldDirection(l.world, glm::vec3(0.0f, 0.0f, -1.0f));
    } else {
        if (warnings && l.type == "spot")
            warnings->push_back(echoed(source) + ": spot light \"" + echoed(l.name) + "\" is the key light, drawn as a point light (no cone)");
        scene.keyLight().position = worldPoint(l.world, glm::vec3(0.0f));
    }
    scene.keyLight().color = l.color;
    for (std::size_t i = 1; i < lights.size() && i < std::size_t(kMaxLights); ++i) scene.lights.push_back(fillLightOf(lights[i]));
}

LoadedScene loadGltfScene(const std::string& path, const SceneLoadOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    GltfContent content = readGltfContent(path);
    LoadedScene out;
    out.warnings = content.warnings;
    Scene& scene = out.scene;
    scene.source = path;
    if (options.width > 0) scene.image.width = options.width;
    if (options.height > 0) scene.image.height = options.height;
    scene.image.background = kBareMeshBackground;

    MeshLoadOptions meshOptions;
    meshOptions.flipNormals = options.flipNormals;
    meshOptions.recomputeNormals = options.recomputeNormals;
    FinishedGltf finished = finishGltfPlacements(content, path, meshOptions);
    for (const LoadedMesh& part : finished.parts) {
        out.warnings.insert(out.warnings.end(), part.warnings.begin(), part.warnings.end());
        out.normalSeconds += part.normalSeconds;
    }
    const std::optional<std::size_t> played = chooseGltfAnimation(content.rig, options.animationName, path);
    auto animation = std::make_shared<SceneAnimation>();
    animation->files.resize(1);
    for (const GltfPlacement& placement : finished.placements) {
        animation->files[0].objects.push_back({scene.objects.size(), placement.visit, glm::mat4(1.0f)});
        SceneObject object;
        object.name = placement.node;
        object.mesh = finished.parts[placement.part].mesh;
        object.model = placement.world;
        object.materials = object.mesh->fileMaterials;
        object.material = object.materials.front();
        scene.objects.push_back(std::move(object));
    }
    for (const SceneObject& o : scene.objects) out.triangles += o.mesh->triangleCount();

    const GltfCamera* camera = chooseCamera(content, options.cameraName, path);
    if (camera) {
        placeCamera(scene, *camera);
    } else {
        scene.camera.fovy = 45.0f;
        frameScene(scene);
    }
    if (!content.lights.empty())
        placeGltfLights(scene, content.lights, content.source, &out.warnings);
    else
        placeLightBehindEye(scene);
    if (played) {
        AnimatedGltf& file = animation->files[0];
        file.source = path;
        file.rig = std::move(content.rig);
        file.animation = *played;
        animation->name = file.rig.animations[*played].name;
        animation->duration = file.rig.animations[*played].duration;
        animation->bareScene = true;
        if (camera) animation->camera = *camera;
        animation->restCamera = scene.camera;
        animation->cameraDistance = glm::length(scene.camera.target - scene.camera.eye);
        animation->lights = content.lights;
        animation->lightBehindEye = content.lights.empty();
        out.animation = std::move(animation);
    }
    out.loadSeconds = secondsSince(start) - out.normalSeconds;
    return out;
}

}  // namespace celray
