// A scene posed at one time of its glTF animation.
#include "toon/scene/scene_animation.hpp"

#include <celray/animation.hpp>

#include <algorithm>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include "toon/scene/gltf_scene.hpp"

namespace celray {

namespace {

// The camera as the loader placed it, not replaced by --eye, --view or the like.
bool sameCamera(const Camera& a, const Camera& b) {
    return a.eye == b.eye && a.target == b.target && a.up == b.up && a.fovy == b.fovy && a.near == b.near && a.far == b.far &&
           a.type == b.type && a.size == b.size && a.explicitMatrices == b.explicitMatrices;
}

}  // namespace

void poseScene(const SceneAnimation& animation, double seconds, const Scene& base, Scene& out) {
    for (std::size_t f = 0; f < animation.files.size(); ++f) {
        const AnimatedGltf& file = animation.files[f];
        const GltfAnimation& played = file.rig.animations[file.animation];
        const std::vector<glm::mat4> worlds = gltfVisitWorlds(file.rig, gltfPose(file.rig.rests, &played, seconds));
        for (const AnimatedGltf::Object& o : file.objects)
            if (o.object < out.objects.size()) out.objects[o.object].model = o.prefix * worlds[o.visit];
        if (f != 0 || !animation.bareScene) continue;
        const bool cameraMoves = animation.camera && sameCamera(base.camera, animation.restCamera);
        if (cameraMoves) {
            out.camera = base.camera;
            aimGltfCamera(out, *animation.camera, worlds[animation.camera->visit], animation.cameraDistance);
        }
        if (!animation.lights.empty()) {
            std::vector<GltfLight> lights = animation.lights;
            for (GltfLight& l : lights) l.world = worlds[l.visit];
            out.lights = base.lights;
            placeGltfLights(out, lights, file.source, nullptr);
        } else if (animation.lightBehindEye && cameraMoves) {
            placeLightBehindEye(out);  // the bare-mesh light stays where it was put: behind the eye
        }
    }
}

void poseSceneAt(const SceneAnimation& animation, double seconds, Scene& scene) {
    const Scene base = scene;  // meshes are shared: a copy of the settings and the object list
    poseScene(animation, seconds, base, scene);
}

AnimationSummary summarizeAnimation(const SceneAnimation& animation) { return {animation.name, animation.duration, animation.fps}; }

void bindGltfObjects(SceneAnimation& animation, const FinishedGltf& file, const std::string& path, std::size_t first,
                     const glm::mat4& prefix, const std::string& wanted) {
    const std::optional<std::size_t> played = chooseGltfAnimation(file.rig, wanted, path);
    if (!played) return;
    AnimatedGltf bound;
    bound.source = path;
    bound.rig = file.rig;
    bound.animation = *played;
    for (std::size_t k = 0; k < file.placements.size(); ++k) bound.objects.push_back({first + k, file.placements[k].visit, prefix});
    const GltfAnimation& a = bound.rig.animations[*played];
    if (animation.files.empty()) animation.name = a.name;
    animation.duration = std::max(animation.duration, a.duration);
    animation.files.push_back(std::move(bound));
}

std::optional<std::size_t> chooseGltfAnimation(const GltfRig& rig, const std::string& wanted, const std::string& path) {
    if (wanted.empty()) return rig.animations.empty() ? std::nullopt : std::optional<std::size_t>(0);
    std::string names;
    for (std::size_t a = 0; a < rig.animations.size(); ++a) {
        if (rig.animations[a].name == wanted) return a;
        names += (names.empty() ? "\"" : ", \"") + echoed(rig.animations[a].name) + "\"";
    }
    throw fileError(path, "has no animation named \"" + echoed(wanted) + "\"" +
                              (names.empty() ? std::string(" (it has no animations)") : " (its animations: " + names + ")"));
}

}  // namespace celray
