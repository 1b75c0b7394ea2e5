#pragma once
// The options every scene-consuming subcommand (render, raster, compare, bench) accepts, and how
// they override the scene file.
#include <functional>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "tracer/cli/camera_arguments.hpp"
#include "tracer/cli/command_support.hpp"
#include <celray/scene_file.hpp>

namespace celray::cli {

struct SceneArguments {
    std::string scene;
    std::string size;          // "WxH"
    bool shadows = false;
    int samples = 0;           // 0: the scene's value
    bool flipNormals = false;
    bool recomputeNormals = false;
    bool weld = false;                 // --weld
    std::optional<float> smoothAngle;  // --smooth-angle DEG
    std::string preset;
    std::string lighting;
    std::string background;    // "R,G,B"
    CameraArguments camera;    // --view, --eye, --target, --up, --fovy
    std::string cameraName;    // --camera: a glTF scene's camera by name
    std::string animationName; // --animation: a glTF scene's animation by name
    bool lines = false;        // --lines: the scene's default line style on
    float lineWidth = 0.0f;    // 0: the scene's value
    bool verbose = false;
};

void addSceneArguments(CLI::App& command, SceneArguments& args);

// --weld and --smooth-angle DEG, for every command that loads meshes (render, raster, compare,
// bench, info). A bad angle (negative, above 180, NaN) is a UsageError naming the option.
void addNormalArguments(CLI::App& command, bool& weld, std::optional<float>& smoothAngle);
void checkSmoothAngle(const std::optional<float>& smoothAngle);

// Loads the scene, applies the overrides, validates it; prints mesh warnings. Adds "load" and
// "normals" to the timer. `onGeometryReady`: SceneLoadOptions::onGeometryReady.
LoadedScene loadSceneWithArguments(const SceneArguments& args, StageTimer& timer,
                                   std::function<void(const Scene&)> onGeometryReady = {});

}  // namespace celray::cli
