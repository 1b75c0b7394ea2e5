#pragma once
// A scene as both back ends consume it. Loaded from a JSON scene file or built around a bare mesh.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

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
};

struct SceneObject {
    std::shared_ptr<const TriangleMesh> mesh;
    glm::mat4 model{1.0f};
    Material material;
    // The object's own line style (its "lines" block merged over the scene's); unset: the scene's.
    std::optional<LineStyle> lines;
};

struct Scene {
    std::string source;  // the scene or mesh file, for messages
    ImageSettings image;
    Camera camera;
    Light light;
    ToonPreset toon;
    bool shadows = false;
    LineStyle lines;  // the default style of every object without its own
    std::vector<SceneObject> objects;
};

}  // namespace celray
