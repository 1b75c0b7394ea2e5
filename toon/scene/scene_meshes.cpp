// The meshes a scene description names, each distinct (file, flip, weld, smooth angle, normal smoothing) read once
// and all of them in parallel; with SceneLoadOptions::onGeometryReady, the caller hears when their
// geometry is final, before their normals and topology summaries are made.
#include <celray/scene_file.hpp>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <tbb/parallel_for.h>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"
#include "toon/base/timing.hpp"
#include "toon/scene/gltf_placements.hpp"
#include "toon/scene/scene_animation.hpp"

namespace celray {

LoadedScene loadSceneMeshes(SceneDescription description, const SceneLoadOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    // Each distinct (file, flip, weld, smooth angle) is read once and shared by every object that
    // uses it; an object's own "weld" and "smoothAngle" override the options.
    using MeshKey = std::tuple<std::string, bool, bool, std::optional<float>, int>;
    std::map<MeshKey, std::size_t> slotOf;
    std::vector<MeshKey> keys;
    std::vector<std::size_t> objectSlot;
    for (std::size_t i = 0; i < description.meshPaths.size(); ++i) {
        const std::optional<bool> weld = i < description.weld.size() ? description.weld[i] : std::nullopt;
        const std::optional<float> angle = i < description.smoothAngle.size() ? description.smoothAngle[i] : std::nullopt;
        const MeshKey key(description.meshPaths[i], description.flipNormals[i] != options.flipNormals, weld.value_or(options.weld),
                          angle ? angle : options.smoothAngle, i < description.smoothNormals.size() ? description.smoothNormals[i] : 0);
        auto [it, inserted] = slotOf.emplace(key, keys.size());
        if (inserted) keys.push_back(key);
        objectSlot.push_back(it->second);
    }
    // With a caller waiting for the geometry, the normals and topology summaries come after it.
    const bool overlap = bool(options.onGeometryReady);
    // A glTF file keeps its meshes and the nodes that place them (its parts); any other file is
    // one part placed once, as the object itself.
    std::vector<FinishedGltf> files(keys.size());
    std::vector<char> isGltf(keys.size(), 0);
    std::vector<std::string> errors(keys.size());
    tbb::parallel_for(std::size_t(0), keys.size(), [&](std::size_t k) {
        try {
            MeshLoadOptions meshOptions;
            meshOptions.deferAnalysis = overlap;
            meshOptions.flipNormals = std::get<1>(keys[k]);
            meshOptions.recomputeNormals = options.recomputeNormals;
            meshOptions.weld = std::get<2>(keys[k]);
            meshOptions.smoothAngle = std::get<3>(keys[k]);
            meshOptions.smoothNormals = std::get<4>(keys[k]);
            const std::string& path = std::get<0>(keys[k]);
            if (isGltfFile(path)) {
                requireReadableFile(path, "mesh");
                const GltfContent content = readGltfContent(path);
                files[k] = finishGltfPlacements(content, path, meshOptions);
                if (!files[k].parts.empty()) {
                    LoadedMesh& first = files[k].parts.front();
                    first.warnings.insert(first.warnings.begin(), content.warnings.begin(), content.warnings.end());
                }
                isGltf[k] = 1;
            } else {
                files[k].parts.push_back(loadMesh(path, meshOptions));
            }
        } catch (const std::exception& e) {
            errors[k] = e.what();
        }
    });
    for (const std::string& e : errors)
        if (!e.empty()) throw Error(e);  // the first in scene order, whatever finished first

    LoadedScene out;
    out.scene = std::move(description.scene);
    out.ignoredKeys = std::move(description.ignoredKeys);
    std::vector<SceneObject> described = std::move(out.scene.objects);
    out.scene.objects.clear();
    std::vector<std::size_t> origin;  // per object made: the described object it comes from
    auto animation = std::make_shared<SceneAnimation>();
    animation->fps = description.fps;
    for (std::size_t i = 0; i < described.size(); ++i) {
        const FinishedGltf& file = files[objectSlot[i]];
        const bool gltf = isGltf[objectSlot[i]];
        const std::string wanted = i < description.animations.size() ? description.animations[i] : "";
        if (!wanted.empty() && !gltf)
            throw fileError(out.scene.source, "objects[" + std::to_string(i) + "].animation: the object's mesh is not a glTF file, which alone has animations");
        // A glTF file's animation is chosen by the object, else the command line (where the file has it).
        if (gltf)
            bindGltfObjects(*animation, file, std::get<0>(keys[objectSlot[i]]), out.scene.objects.size(), described[i].model,
                            !wanted.empty() ? wanted : options.animationName);
        const bool given = i < description.materialGiven.size() && description.materialGiven[i];
        // A glTF's nodes become one object each, sharing their meshes (instanced by the tracer as a
        // bare glTF's are), under the object's own transform, material and lines.
        const std::vector<GltfPlacement> single{GltfPlacement{0, glm::mat4(1.0f), ""}};
        for (const GltfPlacement& placement : gltf ? file.placements : single) {
            SceneObject object = described[i];
            object.mesh = file.parts[placement.part].mesh;
            if (gltf) object.model = described[i].model * placement.world;
            if (!given && !object.mesh->fileMaterials.empty()) {
                object.materials = object.mesh->fileMaterials;
                object.material = object.materials.front();
            }
            out.scene.objects.push_back(std::move(object));
            origin.push_back(i);
        }
    }
    // Where a glTF placed several, the objects keep the names of their places in the file (the
    // default "object<index>" would count the made objects), so outputs that name objects
    // (Cryptomatte) see the scene file's objects.
    if (out.scene.objects.size() != described.size())
        for (std::size_t k = 0; k < out.scene.objects.size(); ++k)
            if (out.scene.objects[k].name.empty()) out.scene.objects[k].name = "object" + std::to_string(origin[k]);
    if (overlap) {
        options.onGeometryReady(out.scene);
        std::vector<LoadedMesh*> all;
        for (FinishedGltf& file : files)
            for (LoadedMesh& part : file.parts) all.push_back(&part);
        tbb::parallel_for(std::size_t(0), all.size(), [&](std::size_t k) { completeMeshAnalysis(*all[k]); });
    }
    for (const FinishedGltf& file : files)
        for (const LoadedMesh& m : file.parts) {
            out.warnings.insert(out.warnings.end(), m.warnings.begin(), m.warnings.end());
            out.normalSeconds += m.normalSeconds;
        }
    for (const SceneObject& o : out.scene.objects) out.triangles += o.mesh->triangleCount();
    if (!animation->files.empty()) out.animation = std::move(animation);
    out.loadSeconds = secondsSince(start) - out.normalSeconds;
    return out;
}

}  // namespace celray
