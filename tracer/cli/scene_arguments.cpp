#include "tracer/cli/scene_arguments.hpp"

#include <sstream>

#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_validation.hpp>
#include "toon/shading/setting_names.hpp"
#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

void addSceneArguments(CLI::App& command, SceneArguments& args) {
    command.add_option("scene", args.scene, "JSON or glTF (.gltf .glb) scene file, or a mesh file (.obj .ply .off .stl) to frame automatically")->required();
    command.add_option("--size", args.size, "image size WIDTHxHEIGHT (overrides the scene's image size)");
    command.add_flag("--shadows", args.shadows, "trace shadow rays: points that cannot see the light fall to the lowest band");
    command.add_option("--samples", args.samples, "anti-aliasing: NxN stratified samples per pixel (1 = one ray through the centre)")
        ->check(CLI::Range(1, kMaxSamples));
    command.add_flag("--flip-normals", args.flipNormals, "reverse the winding and normals of every mesh (meshes wound inward)");
    command.add_flag("--recompute-normals", args.recomputeNormals, "ignore normals stored in mesh files");
    addNormalArguments(command, args.weld, args.smoothAngle);
    command.add_option("--preset", args.preset, "toon preset (seed, point, cel, soft); cel also turns the feature lines on");
    command.add_option("--lighting", args.lighting, "light direction rule: seed (the report's quirk) or point (normalize(light - P))");
    command.add_option("--background", args.background, "background colour R,G,B in [0, 1] (overrides the scene's image.background)");
    command.add_flag("--lines", args.lines, "draw feature lines (outline, crease, depth, material) with the scene's line style, 2 px wide unless it says otherwise");
    command.add_option("--line-width", args.lineWidth, "feature-line width in pixels of the output image (turns lines on)")
        ->check(CLI::Range(0.25f, 64.0f));
    addCameraArguments(command, args.camera);
    command.add_option("--camera", args.cameraName, "a glTF scene's camera by name (default: its first camera in node order)");
    command.add_option("--animation", args.animationName,
                       "a glTF scene's animation by name (default: its first); frame K shows time (K-1)/fps, --fps");
    command.add_flag("-v,--verbose", args.verbose, "print the time of each stage");
}

void addNormalArguments(CLI::App& command, bool& weld, std::optional<float>& smoothAngle) {
    command.add_flag("--weld", weld,
                     "merge vertices at the same position (and texture coordinate) before normals are made; a scene object's \"weld\" overrides it");
    command.add_option_function<float>(
        "--smooth-angle", [&smoothAngle](const float& degrees) { smoothAngle = degrees; },
        "auto smooth: normals smooth across edges below DEG degrees (0 to 180), hard above; replaces file normals");
}

void checkSmoothAngle(const std::optional<float>& smoothAngle) {
    // NaN passes any range check, so the test is written to fail for it.
    if (smoothAngle && !(*smoothAngle >= 0.0f && *smoothAngle <= 180.0f))
        throw UsageError("--smooth-angle " + (std::ostringstream() << *smoothAngle).str() + ": expected degrees from 0 to 180");
}

LoadedScene loadSceneWithArguments(const SceneArguments& args, StageTimer& timer, std::function<void(const Scene&)> onGeometryReady) {
    checkSmoothAngle(args.smoothAngle);
    SceneLoadOptions options;
    options.flipNormals = args.flipNormals;
    options.recomputeNormals = args.recomputeNormals;
    options.weld = args.weld;
    options.smoothAngle = args.smoothAngle;
    options.cameraName = args.cameraName;
    options.animationName = args.animationName;
    options.onGeometryReady = std::move(onGeometryReady);
    if (!args.size.empty()) parseSize(args.size, options.width, options.height);
    const CameraOverrides camera = parseCameraArguments(args.camera);
    const glm::vec3 background = args.background.empty() ? glm::vec3(0.0f) : parseBackground(args.background);
    LoadedScene loaded = loadSceneFile(args.scene, options);
    printWarnings(loaded.warnings);
    timer.add("load", loaded.loadSeconds);
    timer.add("normals", loaded.normalSeconds);

    Scene& scene = loaded.scene;
    if (args.shadows) scene.shadows = true;
    if (args.samples != 0) scene.image.samples = args.samples;
    if (!args.preset.empty()) {
        try {
            scene.toon = presetByName(args.preset);
            if (scene.toon.featureLines && !scene.lines.enabled) scene.lines.kinds = scene.toon.lineKinds;  // lines it turns on draw its kinds
            if (scene.toon.featureLines) scene.lines.enabled = true;  // cel draws feature lines
        } catch (const Error& e) {
            throw UsageError(std::string("--preset: ") + e.what());
        }
    }
    if (!args.lighting.empty() && !parseLightingMode(args.lighting, scene.toon.lighting))
        throw UsageError("--lighting " + args.lighting + ": expected seed or point");
    if (!args.background.empty()) scene.image.background = background;
    if (args.lines || args.lineWidth > 0.0f) scene.lines.enabled = true;
    if (args.lineWidth > 0.0f) {
        scene.lines.width = args.lineWidth;
        for (SceneObject& object : scene.objects) {
            if (object.lines) object.lines->width = args.lineWidth;
            if (object.material.lines) object.material.lines->width = args.lineWidth;
            for (Material& material : object.materials)
                if (material.lines) material.lines->width = args.lineWidth;
        }
    }
    applyCameraOverrides(camera, scene, isMeshFile(args.scene));
    noteIgnoredKeys(loaded, args.verbose);
    validateScene(scene);
    return loaded;
}

}  // namespace celray::cli
