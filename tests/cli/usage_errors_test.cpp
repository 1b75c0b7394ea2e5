// The command line's contract for being called wrongly: a usage error (unknown command or option,
// a missing or malformed argument, a value out of range) is exactly two lines, "celray: <what is
// wrong>" and "try: celray <command> --help", with exit status 2 and no output file; a mistyped
// name gets the nearest valid one. Input errors stay one line and exit 1; --help and --version exit 0.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/version.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::string defaultScene() { return sourceDir() + "/scenes/default.json"; }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs `arguments` and expects the two lines, exit 2 and (when given) no file at `output`.
void expectUsageError(const std::string& arguments, const std::string& first, const std::string& command,
                      const std::string& output = "") {
    const Outcome r = runCelray(arguments);
    EXPECT_EQ(r.signal, 0) << arguments << "\n" << r.output;
    EXPECT_EQ(r.exitCode, 2) << arguments << "\n" << r.output;
    const std::string help = command.empty() ? "try: celray --help" : "try: celray " + command + " --help";
    EXPECT_EQ(r.lines(), (std::vector<std::string>{first, help})) << arguments << "\n" << r.output;
    if (!output.empty()) {
        EXPECT_FALSE(fileExists(output)) << arguments;
    }
}

}  // namespace

TEST(UsageErrors, AMistypedOptionNamesTheCommandAndTheNearestOption) {
    TempDir dir;
    const std::string out = dir.file("a.png");
    expectUsageError("render " + defaultScene() + " --shadow -o " + out, "celray: render: unknown option --shadow (did you mean --shadows?)",
                     "render", out);
    expectUsageError("render " + defaultScene() + " --smaples 2 -o " + out, "celray: render: unknown option --smaples (did you mean --samples?)",
                     "render", out);
    expectUsageError("raster " + defaultScene() + " --gl-platfrom device -o " + out,
                     "celray: raster: unknown option --gl-platfrom (did you mean --gl-platform?)", "raster", out);
    // An abbreviation of exactly one option names it; nothing near gets no guess.
    expectUsageError("render " + defaultScene() + " --recomp -o " + out,
                     "celray: render: unknown option --recomp (did you mean --recompute-normals?)", "render", out);
    expectUsageError("render " + defaultScene() + " --zzzzzz -o " + out, "celray: render: unknown option --zzzzzz", "render", out);
    // --name=value is the option --name.
    expectUsageError("render " + defaultScene() + " --shadow=1 -o " + out, "celray: render: unknown option --shadow (did you mean --shadows?)",
                     "render", out);
    // The unknown word is the likelier mistake even when CLI11 first misses a required option.
    expectUsageError("render " + defaultScene() + " -0 " + out, "celray: render: unknown option -0", "render", out);
}

TEST(UsageErrors, AMistypedOrMissingCommandSuggestsOrListsTheCommands) {
    expectUsageError("rendr " + defaultScene() + " -o x.png", "celray: unknown command rendr (did you mean render?)", "");
    expectUsageError("compre " + defaultScene(), "celray: unknown command compre (did you mean compare?)", "");
    expectUsageError("paint", "celray: unknown command paint", "");
    expectUsageError("", "celray: no command given (render, raster, shaders, compare, bench, info or merge)", "");
    expectUsageError("--shadows", "celray: unknown option --shadows", "");
}

TEST(UsageErrors, MissingArgumentsAndValuesAreNamed) {
    TempDir dir;
    expectUsageError("render " + defaultScene(), "celray: render: -o/--output is required", "render");
    expectUsageError("render -o " + dir.file("a.png"), "celray: render: the scene argument is required", "render", dir.file("a.png"));
    expectUsageError("render " + defaultScene() + " -o", "celray: render: --output needs a value", "render");
    expectUsageError("shaders", "celray: shaders: the folder argument is required", "shaders");
}

TEST(UsageErrors, BadOptionValuesAreUsageErrors) {
    TempDir dir;
    const std::string out = dir.file("a.png");
    const std::string render = "render " + defaultScene() + " -o " + out + " ";
    expectUsageError(render + "--samples abc", "celray: --samples abc: expected an integer in 1..16", "render", out);
    expectUsageError(render + "--samples 0", "celray: --samples 0: expected an integer in 1..16", "render", out);
    expectUsageError(render + "--samples 17", "celray: --samples 17: expected an integer in 1..16", "render", out);
    expectUsageError(render + "--threads 5000", "celray: --threads 5000: expected an integer in 0..4096", "render", out);
    expectUsageError(render + "--threads 2.5", "celray: --threads 2.5: expected an integer in 0..4096", "render", out);
    expectUsageError("compare " + defaultScene() + " --tolerance many -o " + dir.file("c"), "celray: --tolerance many: expected an integer",
                     "compare");
    // A value that swallowed the next option is reported as that value, not as the word left over.
    expectUsageError("render " + defaultScene() + " --samples -o " + out, "celray: --samples -o: expected an integer in 1..16", "render", out);
    expectUsageError(render + "--quality best", "celray: --quality best: expected low, medium or high", "render", out);
    expectUsageError(render + "--lighting sun", "celray: --lighting sun: expected seed or point", "render", out);
    expectUsageError(render + "--size 0x10", "celray: --size 0x10: expected WIDTHxHEIGHT with positive integers, e.g. 1920x1080", "render",
                     out);
    // Too large a side is the option's fault, not the scene file's.
    expectUsageError(render + "--size 100000x10", "celray: --size 100000x10: larger than the limit of 32768 pixels a side", "render", out);
    expectUsageError("raster " + defaultScene() + " --gl-platform x11 -o " + out, "celray: --gl-platform x11: expected auto, device or surfaceless",
                     "raster", out);
    expectUsageError("bench --series 1q --repeat 1",
                     "celray: --series 1q: \"1q\" is not a triangle count (e.g. 10k,100k,1m,10m; 100 to 200m)", "bench");
}

TEST(UsageErrors, InputErrorsStayOneLineAndExitOne) {
    TempDir dir;
    const Outcome r = runCelray("render " + dir.file("missing.json") + " -o " + dir.file("a.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.lines()[0].rfind("celray: " + dir.file("missing.json") + ": ", 0), 0u) << r.output;
}

TEST(UsageErrors, HelpAndVersionExitZero) {
    const Outcome help = runCelray("render --help");
    EXPECT_EQ(help.exitCode, 0) << help.output;
    EXPECT_NE(help.output.find("--shadows"), std::string::npos) << help.output;
    const Outcome top = runCelray("--help");
    EXPECT_EQ(top.exitCode, 0) << top.output;
    EXPECT_NE(top.output.find("--version"), std::string::npos) << top.output;

    const Outcome version = runCelray("--version");
    EXPECT_EQ(version.exitCode, 0) << version.output;
    const auto lines = version.lines();
    ASSERT_EQ(lines.size(), 3u) << version.output;  // celray, the libraries, what is loaded only when needed
    EXPECT_EQ(lines[0], std::string("celray ") + celray::version());
    for (const char* library : {"Embree 3.", "OpenImageIO 2.", "OpenMesh ", "oneTBB 20", "libspng 0."})
        EXPECT_NE(lines[1].find(library), std::string::npos) << library << " in: " << lines[1];
}

TEST(UsageErrors, MoreThreadsThanCoresRunSilently) {
    TempDir dir;
    const Outcome r = runCelray("render " + defaultScene() + " --size 64x36 --threads 64 -o " + dir.file("a.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output, "") << "no TBB warning about the worker limit";
    EXPECT_TRUE(fileExists(dir.file("a.png")));
}

TEST(UsageErrors, ShadersRefusesToWriteOverEditedFilesWithoutForce) {
    TempDir dir;
    Outcome r = runCelray("shaders " + dir.path());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::string frag = dir.file("phong.frag");
    const std::string seed = readText(frag);
    ASSERT_FALSE(seed.empty());
    // The same files again: nothing is lost, so no refusal.
    r = runCelray("shaders " + dir.path());
    EXPECT_EQ(r.exitCode, 0) << r.output;

    writeText(frag, seed + "// my change\n");
    r = runCelray("shaders " + dir.path());
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.lines(), std::vector<std::string>{"celray: " + frag + ": exists and differs from the seed's; not written over (--force replaces it)"});
    EXPECT_EQ(readText(frag), seed + "// my change\n");

    r = runCelray("shaders --force " + dir.path());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(readText(frag), seed);
}

TEST(UsageErrors, VerboseNamesTheKeysTheSeedPresetIgnores) {
    TempDir dir;
    writeText(dir.file("cube.obj"),
              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    const std::string scene = dir.file("s.json");
    writeText(scene, R"({"image": {"width": 32, "height": 24}, "camera": {"eye": [2, 2, 3], "target": [0.5, 0.5, 0.5]},
        "light": {"position": [3, 4, 5, 1], "color": [1, 0.5, 0.5]},
        "objects": [{"mesh": "cube.obj"}, {"mesh": "cube.obj", "material": {"diffuseColor": [1, 0, 0], "specularColor": [1, 1, 1], "opacity": 0.5}}]})");
    const std::string note = "celray: note: " + scene +
                             ": the seed preset ignores light.color, objects[1].material.specularColor "
                             "(later presets may use them)";
    Outcome r = runCelray("render " + scene + " -v -o " + dir.file("a.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(note + "\n"), std::string::npos) << r.output;
    r = runCelray("render " + scene + " -o " + dir.file("b.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("ignores"), std::string::npos) << "only with --verbose:\n" << r.output;
}

TEST(UsageErrors, HdrRendersWithoutComplaint) {
    // Radiance HDR holds RGB only; celray writes the render's colour (tests/toon/image_file_test.cpp).
    TempDir dir;
    for (const char* name : {"a.hdr"}) {
        const Outcome r = runCelray("render " + defaultScene() + " --size 32x18 -o " + dir.file(name));
        EXPECT_EQ(r.exitCode, 0) << name << "\n" << r.output;
        EXPECT_EQ(r.output, "") << name;
        EXPECT_TRUE(fileExists(dir.file(name))) << name;
    }
}
