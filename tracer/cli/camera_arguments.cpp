#include "tracer/cli/camera_arguments.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <celray/error.hpp>
#include <celray/framing.hpp>
#include "toon/scene/view_names.hpp"
#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

namespace {

// A strict number: the whole text, finite as a float (what the camera stores).
bool parseNumber(const std::string& text, float& out) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text.front()))) return false;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE) return false;
    out = float(value);
    return std::isfinite(out);
}

std::string given(const char* option, const std::string& value) { return value.empty() ? "" : std::string(option) + " " + value; }

}  // namespace

void addCameraArguments(CLI::App& command, CameraArguments& args) {
    command.add_option("--view", args.view, "re-frame the whole scene from its principal axes: front, back, left, right, top or three-quarter");
    command.add_option("--eye", args.eye, "camera position X,Y,Z (after --view)");
    command.add_option("--target", args.target, "point the camera looks at, X,Y,Z (after --view)");
    command.add_option("--up", args.up, "camera up X,Y,Z; for a bare mesh also the file's up (0,0,1: a Z-up model)");
    command.add_option("--fovy", args.fovy, "vertical field of view in degrees, in (0, 180)");
}

glm::vec3 parseTriple(const std::string& option, const std::string& text, const std::string& expected) {
    glm::vec3 out(0.0f);
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = i < 2 ? text.find(',', start) : text.size();
        if (comma == std::string::npos || !parseNumber(text.substr(start, comma - start), out[i]))
            throw UsageError(option + " " + text + ": expected " + expected);
        start = comma + 1;
    }
    return out;
}

glm::vec3 parseBackground(const std::string& text) {
    const std::string expected = "R,G,B: three numbers in [0, 1] separated by commas, e.g. 0.82,0.85,0.88";
    const glm::vec3 colour = parseTriple("--background", text, expected);
    for (int i = 0; i < 3; ++i)
        if (!(colour[i] >= 0.0f && colour[i] <= 1.0f)) throw UsageError("--background " + text + ": expected " + expected);
    return colour;
}

CameraOverrides parseCameraArguments(const CameraArguments& args) {
    CameraOverrides out;
    const std::string point = "X,Y,Z: three numbers separated by commas, e.g. ";
    if (!args.eye.empty()) out.eye = parseTriple("--eye", args.eye, point + "0,1,4");
    if (!args.target.empty()) out.target = parseTriple("--target", args.target, point + "0,0,0");
    if (!args.up.empty()) {
        out.up = parseTriple("--up", args.up, point + "0,1,0");
        if (glm::length(*out.up) == 0.0f) throw UsageError("--up " + args.up + ": up is the zero vector");
    }
    float fovy = 0.0f;
    if (!args.fovy.empty()) {
        if (!(parseNumber(args.fovy, fovy) && fovy > 0.0f && fovy < 180.0f))
            throw UsageError("--fovy " + args.fovy + ": expected degrees in (0, 180), e.g. 45");
        out.fovy = fovy;
    }
    View view = View::ThreeQuarter;
    if (!args.view.empty()) {
        if (!parseView(args.view, view)) throw UsageError("--view " + args.view + ": expected one of " + viewNames());
        out.view = view;
    }
    for (const std::string& part : {given("--view", args.view), given("--eye", args.eye), given("--target", args.target),
                                    given("--up", args.up), given("--fovy", args.fovy)})
        if (!part.empty()) out.given += (out.given.empty() ? "" : " ") + part;
    return out;
}

void applyCameraOverrides(const CameraOverrides& overrides, Scene& scene, bool bareMesh) {
    if (overrides.given.empty()) return;
    Camera& camera = scene.camera;
    if (overrides.fovy) camera.fovy = *overrides.fovy;
    // fovy and the file's up are inputs of the framing, so a framed camera is framed again with them.
    const bool reframe = overrides.view || (bareMesh && (overrides.up || overrides.fovy));
    if (reframe) {
        FramingOptions framing;
        framing.view = overrides.view.value_or(View::ThreeQuarter);
        if (overrides.up) framing.up = *overrides.up;
        frameScene(scene, framing);
    }
    if (overrides.eye) camera.eye = *overrides.eye;
    if (overrides.target) camera.target = *overrides.target;
    if (overrides.up) camera.up = *overrides.up;
    try {
        validateCamera(camera, overrides.given);
    } catch (const Error& e) {
        throw UsageError(e.what());  // "--eye 0,0,0: camera: eye and target are the same point"
    }
    if ((bareMesh || reframe) && (overrides.eye || overrides.target)) fitClipPlanes(scene);
    if (bareMesh) placeLightBehindEye(scene);
}

}  // namespace celray::cli
