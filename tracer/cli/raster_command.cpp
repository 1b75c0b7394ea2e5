#include "toon/base/timing.hpp"
#include "tracer/cli/commands.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "toon/raster/gl_platform_names.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/raster/shader_sources.hpp"
#include "tracer/cli/output_arguments.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/view_warnings.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/image_file.hpp>
#include <celray/error.hpp>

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
    StageTimer timer;
    LoadedScene loaded = loadSceneWithArguments(args.scene, timer);
    applyOutputArguments(args.encoding, loaded.scene);
    const Scene& scene = loaded.scene;
    refuseToOverwriteInputs(args.output, scene);
    if (scene.shadows) std::fprintf(stderr, "celray: note: the raster version has no shadows (the seed's program casts none)\n");
    if (!scene.image.filter.isPixelBox())
        std::fprintf(stderr, "celray: note: the raster version resolves its multisamples with OpenGL's box; image.filter applies to render\n");

    RasterOptions options;
    options.platform = platform;
    options.shaderFolder = args.shaders;
    raster::RasterRenderer renderer(scene, options);
    const raster::RasterSetup& setup = renderer.setup();
    for (const std::string& note : setup.notes) ProgressLine::note("note: " + note);
    timer.add("context", setup.contextSeconds);
    timer.add("compile", setup.compileSeconds);
    timer.add("upload", setup.uploadSeconds);
    const raster::RasterFrame frame = renderer.render();
    timer.add("draw", frame.drawSeconds);
    timer.add("read", frame.readSeconds);

    const auto writeStart = std::chrono::steady_clock::now();
    if (scene.image.alpha || scene.image.colorSpace != ColorSpace::Raw || isFloatFormat(args.output))
        writeImage(toImage(frame.image), args.output, imageEncoding(scene));
    else
        writeImage(frame.image, args.output);  // the 8-bit frame as read back
    timer.add("write", secondsSince(writeStart));
    // The raster has no hit records: the same coarse grid of traced rays tells what the camera sees.
    const auto checkStart = std::chrono::steady_clock::now();
    BuildOptions build;
    build.cancel = &interruptFlag();
    const TraceScene traced(scene, build);
    printWarnings(viewWarnings(scene, traced, frame.image));
    timer.add("view check", secondsSince(checkStart));
    timer.print(args.scene.verbose);
    if (args.scene.verbose)
        std::fprintf(stderr, "celray: %zu triangles, %dx%d, %s, %s\n", loaded.triangles, scene.image.width, scene.image.height,
                     setup.colorProgram.c_str(), renderer.deviceDescription().c_str());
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
    command->callback([args, &exitCode] { exitCode = runRaster(*args); });

    CLI::App* shaders = app.add_subcommand("shaders", "write the seed's phong.vert and phong.frag, to start a --raster-shaders folder from");
    shaders->add_option("folder", args->writeShaders, "an existing folder")->required();
    shaders->add_flag("--force", args->force, "write over a phong.vert or phong.frag that differs from the seed's");
    shaders->callback([args] { writeShaderFolder(*args); });
}

}  // namespace celray::cli
