// The meshes a scene description names, each distinct (file, flip, weld, smooth angle) read once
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
#include "toon/base/timing.hpp"

namespace celray {

LoadedScene loadSceneMeshes(SceneDescription description, const SceneLoadOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    // Each distinct (file, flip, weld, smooth angle) is read once and shared by every object that
    // uses it; an object's own "weld" and "smoothAngle" override the options.
    using MeshKey = std::tuple<std::string, bool, bool, std::optional<float>>;
    std::map<MeshKey, std::size_t> slotOf;
    std::vector<MeshKey> keys;
    std::vector<std::size_t> objectSlot;
    for (std::size_t i = 0; i < description.meshPaths.size(); ++i) {
        const std::optional<bool> weld = i < description.weld.size() ? description.weld[i] : std::nullopt;
        const std::optional<float> angle = i < description.smoothAngle.size() ? description.smoothAngle[i] : std::nullopt;
        const MeshKey key(description.meshPaths[i], description.flipNormals[i] != options.flipNormals, weld.value_or(options.weld),
                          angle ? angle : options.smoothAngle);
        auto [it, inserted] = slotOf.emplace(key, keys.size());
        if (inserted) keys.push_back(key);
        objectSlot.push_back(it->second);
    }
    // With a caller waiting for the geometry, the normals and topology summaries come after it.
    const bool overlap = bool(options.onGeometryReady);
    std::vector<LoadedMesh> meshes(keys.size());
    std::vector<std::string> errors(keys.size());
    tbb::parallel_for(std::size_t(0), keys.size(), [&](std::size_t k) {
        try {
            MeshLoadOptions meshOptions;
            meshOptions.deferAnalysis = overlap;
            meshOptions.flipNormals = std::get<1>(keys[k]);
            meshOptions.recomputeNormals = options.recomputeNormals;
            meshOptions.weld = std::get<2>(keys[k]);
            meshOptions.smoothAngle = std::get<3>(keys[k]);
            meshes[k] = loadMesh(std::get<0>(keys[k]), meshOptions);
        } catch (const std::exception& e) {
            errors[k] = e.what();
        }
    });
    for (const std::string& e : errors)
        if (!e.empty()) throw Error(e);  // the first in scene order, whatever finished first

    LoadedScene out;
    out.scene = std::move(description.scene);
    out.ignoredKeys = std::move(description.ignoredKeys);
    for (std::size_t i = 0; i < out.scene.objects.size(); ++i) {
        SceneObject& object = out.scene.objects[i];
        object.mesh = meshes[objectSlot[i]].mesh;
        const bool given = i < description.materialGiven.size() && description.materialGiven[i];
        if (!given && !object.mesh->fileMaterials.empty()) {
            object.materials = object.mesh->fileMaterials;
            object.material = object.materials.front();
        }
    }
    if (overlap) {
        options.onGeometryReady(out.scene);
        tbb::parallel_for(std::size_t(0), meshes.size(), [&](std::size_t k) { completeMeshAnalysis(meshes[k]); });
    }
    for (const LoadedMesh& m : meshes) {
        out.warnings.insert(out.warnings.end(), m.warnings.begin(), m.warnings.end());
        out.normalSeconds += m.normalSeconds;
    }
    for (const SceneObject& o : out.scene.objects) out.triangles += o.mesh->triangleCount();
    out.loadSeconds = secondsSince(start) - out.normalSeconds;
    return out;
}

}  // namespace celray
