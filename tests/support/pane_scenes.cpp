#include "tests/support/pane_scenes.hpp"

#include <memory>

#include <celray/procedural_meshes.hpp>

namespace celray::testing {

SceneObject paneObject(const Pane& pane, float halfSize) {
    SceneObject object;
    object.mesh = std::make_shared<TriangleMesh>(makeGroundPlane(halfSize, pane.height, 1));
    object.material.diffuseColor = pane.color;
    object.material.ambientColor = 0.25f * pane.color;
    object.material.opacity = pane.opacity;
    return object;
}

Scene panesFromAbove(const std::vector<Pane>& list, int size, bool alpha) {
    Scene scene;
    scene.source = "panes";
    scene.image.width = scene.image.height = size;
    scene.image.alpha = alpha;
    scene.camera.eye = glm::vec3(0.0f, 10.0f, 0.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    scene.camera.fovy = 30.0f;
    scene.camera.near = 1.0f;
    scene.camera.far = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0.2f, 1.0f, 0.1f, 0.0f));
    for (const Pane& pane : list) scene.objects.push_back(paneObject(pane));
    return scene;
}

}  // namespace celray::testing
