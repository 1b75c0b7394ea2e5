#include "toon/base/timing.hpp"
#include "tracer/cli/commands.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "toon/raster/gl_platform_names.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/raster/shader_sources.hpp"
#include "tracer/cli/frame_loop.hpp"
#include "tracer/cli/output_arguments.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/view_warnings.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/image_file.hpp>
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>

namespace celray::cli {

namespace {

struct RasterArguments {
    SceneArguments scene;
    OutputArguments encoding;  // --alpha, --color-space, --filter
    std::string output;
    std::string shaders;
    std::string platform = "auto";
    std::string writeShaders;
    bool force = false;
    FrameArguments frames;  // --frame, --frames, --turntable, --skip-existing
};

// Another run of `celray shaders` on a folder being worked in must not undo the edits.
void writeShaderFolder(const RasterArguments& args) {
    if (!args.force) {
        const std::vector<std::string> edited = raster::seedShadersThatDiffer(args.writeShaders);
        if (!edited.empty()) throw fileError(edited.front(), "exists and differs from the seed's; not written over (--force replaces it)");
    }
    raster::writeSeedShaders(args.writeShaders);
}

GlPlatform platformArgument(const std::string& name) {
    GlPlatform platform;
    if (!parseGlPlatform(name, platform)) throw UsageError("--gl-platform " + name + ": expected auto, device or surfaceless");
    return platform;
}

int runRaster(const RasterArguments& args) {
    checkWritableImagePath(args.output);
    const GlPlatform platform = platformArgument(args.platform);
    planFrames(args.frames, 0, {{"-o", args.output}});  // the options' mistakes before the load
    StageTimer timer;
    LoadedScene loaded = loadSceneWithArguments(args.scene, timer);
    applyOutputArguments(args.encoding, loaded.scene);
    const Scene& scene = loaded.scene;
    refuseToOverwriteInputs(args.output, scene);
    if (scene.shadows) std::fprintf(stderr, "celray: note: the raster version has no shadows (the seed's program casts none)\n");
    if (!scene.image.filter.isPixelBox())
        std::fprintf(stderr, "celray: note: the raster version resolves its multisamples with OpenGL's box; image.filter applies to render\n");

    FramePlan plan = planFrames(args.frames, scene.camera.turntable, {{"-o", args.output}});
    useAnimation(plan, loaded.animation);
    const bool bareMesh = isMeshFile(args.scene.scene);
    RasterOptions options;
    options.platform = platform;
    options.shaderFolder = args.shaders;
    double contextSeconds = 0.0, compileSeconds = 0.0, uploadSeconds = 0.0, drawSeconds = 0.0, readSeconds = 0.0, writeSeconds = 0.0;
    std::string program, device;
    bool notesShown = false, checked = false;
    Scene frameScene = scene;
    runFrames(plan, args.frames.skipExisting, {args.output}, [&](int frame, const std::vector<std::string>& paths, const std::string&) {
        applyFrame(plan, frame, scene, bareMesh, frameScene);
        refuseToOverwriteInputs(paths[0], scene);
        // The renderer draws the scene it was made with: one per frame (the context and the
        // shaders are the cost of a frame here, not the geometry).
        raster::RasterRenderer renderer(frameScene, options);
        const raster::RasterSetup& setup = renderer.setup();
        if (!notesShown)
            for (const std::string& note : setup.notes) ProgressLine::note("note: " + note);
        notesShown = true;
        contextSeconds += setup.contextSeconds;
        compileSeconds += setup.compileSeconds;
        uploadSeconds += setup.uploadSeconds;
        const raster::RasterFrame drawn = renderer.render();
        drawSeconds += drawn.drawSeconds;
        readSeconds += drawn.readSeconds;
        program = setup.colorProgram;
        device = renderer.deviceDescription();

        const auto writeStart = std::chrono::steady_clock::now();
        if (frameScene.image.alpha || frameScene.image.colorSpace != ColorSpace::Raw || isFloatFormat(paths[0]))
            writeImage(toImage(drawn.image), paths[0], imageEncoding(frameScene));
        else
            writeImage(drawn.image, paths[0]);  // the 8-bit frame as read back
        writeSeconds += secondsSince(writeStart);
        if (checked) return;
        checked = true;
        // The raster has no hit records: the same coarse grid of traced rays tells what the camera sees.
        const auto checkStart = std::chrono::steady_clock::now();
        BuildOptions build;
        build.cancel = &interruptFlag();
        const TraceScene traced(frameScene, build);
        printWarnings(viewWarnings(frameScene, traced, drawn.image));
        timer.add("view check", secondsSince(checkStart));
    });
    timer.add("context", contextSeconds);
    timer.add("compile", compileSeconds);
    timer.add("upload", uploadSeconds);
    timer.add("draw", drawSeconds);
    timer.add("read", readSeconds);
    timer.add("write", writeSeconds);
    timer.print(args.scene.verbose);
    if (args.scene.verbose)
        std::fprintf(stderr, "celray: %zu triangles, %dx%d, %s, %s\n", loaded.triangles, scene.image.width, scene.image.height,
                     program.c_str(), device.c_str());
    return 0;
}

}  // namespace

void addRasterCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<RasterArguments>();
    CLI::App* command = app.add_subcommand("raster", "draw the seed's GLSL program with OpenGL (headless EGL) to an image file");
    addSceneArguments(*command, args->scene);
    addOutputArguments(*command, args->encoding);
    command->add_option("-o,--output", args->output, "output image; the format follows the extension (.png .exr .tif .jpg)")->required();
    command->add_option("--raster-shaders", args->shaders,
                        "folder with your own phong.vert and phong.frag (the seed's attribute and uniform names)");
    command->add_option("--gl-platform", args->platform,
                        "EGL route: auto (a GPU's EGL device if one works, else Mesa surfaceless), device or surfaceless");
    addFrameArguments(*command, args->frames);
    command->callback([args, &exitCode] { exitCode = runRaster(*args); });

    CLI::App* shaders = app.add_subcommand("shaders", "write the seed's phong.vert and phong.frag, to start a --raster-shaders folder from");
    shaders->add_option("folder", args->writeShaders, "an existing folder")->required();
    shaders->add_flag("--force", args->force, "write over a phong.vert or phong.frag that differs from the seed's");
    shaders->callback([args] { writeShaderFolder(*args); });
}

}  // namespace celray::cli
