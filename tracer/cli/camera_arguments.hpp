#pragma once
// The camera options every scene-consuming subcommand shares (render, raster, compare, bench):
// --view re-frames the scene's whole geometry by the framing rule (<celray/framing.hpp>), then
// --eye, --target, --up and --fovy set single values. Also the "X,Y,Z" parsing that they and
// --background use.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include <celray/framing.hpp>
#include <celray/scene.hpp>

namespace celray::cli {

struct CameraArguments {
    std::string eye, target, up, fovy, view;  // empty: not given
};

void addCameraArguments(CLI::App& command, CameraArguments& args);

// Three comma-separated finite numbers. Throws UsageError("<option> <text>: expected <expected>").
glm::vec3 parseTriple(const std::string& option, const std::string& text, const std::string& expected);

// --background R,G,B: three numbers in [0, 1].
glm::vec3 parseBackground(const std::string& text);

// The options parsed, before anything is loaded, so a typo is reported at once.
struct CameraOverrides {
    std::optional<glm::vec3> eye, target, up;
    std::optional<float> fovy;
    std::optional<View> view;
    std::string given;  // the options as typed, "--view top --eye 0,5,0", to name in an error
};

// Throws UsageError naming the option for a malformed value.
CameraOverrides parseCameraArguments(const CameraArguments& args);

// Applies them to a loaded scene. A bare mesh keeps the framing's promises: --fovy and --up
// re-frame it (--up also says which way the file's up is, e.g. 0,0,1 for a Z-up model), near and
// far are fitted again when --eye or --target moves the camera, and its light follows the camera.
// Throws UsageError naming the options when validateCamera refuses the result.
void applyCameraOverrides(const CameraOverrides& overrides, Scene& scene, bool bareMesh);

}  // namespace celray::cli
