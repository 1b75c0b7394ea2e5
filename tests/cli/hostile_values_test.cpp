// Values that once slipped through or got a wrong message (issue 28): non-finite numbers on the
// command line, an empty "aovs" list, -o and --aov naming one file through a linked folder, a
// depthThreshold past the top of its range, compare of a scene with alpha, a glTF image or buffer
// with no bytes.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

std::string defaultScene() { return sourceDir() + "/scenes/default.json"; }
std::string cube() { return sourceDir() + "/scenes/meshes/cube.ply"; }

// A scene of the cube with `imageKeys` and `linesKeys` spliced into its blocks.
std::string writeScene(const TempDir& dir, const std::string& name, const std::string& imageKeys, const std::string& lines = "false") {
    const std::string path = dir.file(name);
    writeText(path, R"({"image": {"width": 40, "height": 30)" + imageKeys + R"(}, "lines": )" + lines + R"(, "objects": [{"mesh": ")" +
                        cube() + R"("}]})");
    return path;
}

}  // namespace

TEST(HostileValues, EveryNumberOptionRefusesNanAndInfinity) {
    TempDir dir;
    const std::string out = dir.file("a.png");
    struct Case {
        std::string arguments, option, expected;
    };
    // Every float option of every command; an option with a range names it.
    const std::vector<Case> cases = {
        {"render " + defaultScene() + " -o " + out, "--line-width", "a number in 0.25..64"},
        {"render " + defaultScene() + " -o " + out, "--smooth-angle", "a finite number"},
        {"raster " + defaultScene() + " -o " + out, "--line-width", "a number in 0.25..64"},
        {"compare " + defaultScene() + " -o " + dir.file("c"), "--band-epsilon", "a finite number"},
        {"compare " + defaultScene() + " -o " + dir.file("c"), "--silhouette-epsilon", "a finite number"},
        {"info " + cube(), "--crease-angle", "a finite number"},
        {"info " + cube(), "--smooth-angle", "a finite number"},
        {"bench " + cube() + " --repeat 1", "--smooth-angle", "a finite number"},
    };
    for (const Case& c : cases)
        for (const char* value : {"nan", "-nan", "inf", "-inf", "1e39", "NAN"}) {
            const Outcome r = runCelray(c.arguments + " " + c.option + " " + value);
            const std::string command = c.arguments.substr(0, c.arguments.find(' '));
            EXPECT_EQ(r.exitCode, 2) << c.option << " " << value << "\n" << r.output;
            EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + c.option + " " + value + ": expected " + c.expected,
                                                           "try: celray " + command + " --help"}))
                << r.output;
            EXPECT_FALSE(fileExists(out));
            EXPECT_FALSE(fileExists(dir.file("c")));
        }
    // A finite value still passes, and a value out of range keeps the range's words.
    EXPECT_EQ(runCelray("render " + defaultScene() + " --size 32x24 --line-width 1e-3 -o " + out).lines(),
              (std::vector<std::string>{"celray: --line-width 1e-3: expected a number in 0.25..64", "try: celray render --help"}));
    const Outcome ok = runCelray("render " + defaultScene() + " --size 32x24 --line-width 3 -o " + out);
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
}

TEST(HostileValues, AnEmptyAovsListIsRefusedNotReadAsEveryPass) {
    TempDir dir;
    const std::string scene = writeScene(dir, "s.json", R"(, "aovs": [])");
    const Outcome r = runCelray("render " + scene + " -o " + dir.file("c.png") + " --aov " + dir.file("p.exr"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + scene + ": image.aovs: empty list; leave the key out for every pass"}));
    EXPECT_FALSE(fileExists(dir.file("p.exr")));
    EXPECT_FALSE(fileExists(dir.file("c.png")));
}

TEST(HostileValues, PassesAndColourNamingOneFileThroughALinkedFolderAreRefused) {
    TempDir dir;
    namespace fs = std::filesystem;
    fs::create_directory(dir.file("out"));
    fs::create_directory_symlink(dir.file("out"), dir.file("link"));
    // Neither file exists yet, so only the resolved folders tell that they are one.
    for (const std::string& aov : {dir.file("link/c.exr"), dir.file("out/../link/c.exr"), dir.file("link/./c.exr")}) {
        const Outcome r = runCelray("render " + defaultScene() + " --size 32x24 -o " + dir.file("out/c.exr") + " --aov " + aov);
        EXPECT_EQ(r.exitCode, 2) << r.output;
        ASSERT_FALSE(r.lines().empty()) << r.output;
        EXPECT_EQ(r.lines().front(), "celray: --aov " + aov + ": is the colour image's file too (-o); give the passes a file of their own");
        EXPECT_FALSE(fileExists(dir.file("out/c.exr"))) << aov;
    }
    // A file of their own in the linked folder is fine.
    const Outcome ok = runCelray("render " + defaultScene() + " --size 32x24 -o " + dir.file("out/c.exr") + " --aov " + dir.file("link/p.exr"));
    EXPECT_EQ(ok.exitCode, 0) << ok.output;
    EXPECT_TRUE(fileExists(dir.file("out/c.exr")));
    EXPECT_TRUE(fileExists(dir.file("out/p.exr")));
}

TEST(HostileValues, DepthThresholdMessagesGiveTheRange) {
    TempDir dir;
    for (const char* value : {"1e30", "-1", "0", "1e-9"}) {
        const std::string scene = writeScene(dir, "s.json", "", std::string(R"({"depthThreshold": )") + value + "}");
        const Outcome r = runCelray("render " + scene + " -o " + dir.file("c.png"));
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + scene +
                                                       ": lines.depthThreshold: must be between 1e-6 and 1e6 (a depth jump relative to "
                                                       "the distance from the eye)"}))
            << value;
    }
}

TEST(HostileValues, CompareTakesASceneWithAlphaAsItsOpaqueColour) {
    TempDir dir;
    const std::string opaque = writeScene(dir, "opaque.json", "");
    const std::string alpha = writeScene(dir, "alpha.json", R"(, "alpha": true)");
    const Outcome a = runCelray("compare " + opaque + " -o " + dir.file("a"));
    const Outcome b = runCelray("compare " + alpha + " -o " + dir.file("b"));
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    // The same opaque colour on both sides: the same images, and a note about the alpha.
    for (const char* image : {"raster.png", "trace.png", "diff.png"}) {
        std::ifstream fa(dir.file(std::string("a/") + image), std::ios::binary), fb(dir.file(std::string("b/") + image), std::ios::binary);
        const std::string ba((std::istreambuf_iterator<char>(fa)), {}), bb((std::istreambuf_iterator<char>(fb)), {});
        EXPECT_GT(ba.size(), 100u) << image;
        EXPECT_TRUE(ba == bb) << image;
    }
    std::ifstream report(dir.file("b/report.json"));
    const std::string text((std::istreambuf_iterator<char>(report)), {});
    EXPECT_NE(text.find("asks for alpha; the comparison is of the opaque colour"), std::string::npos) << text.substr(0, 2000);
}

TEST(HostileValues, AGlbBufferOfNoBytesIsNamedNotAStandardLibraryText) {
    TempDir dir;
    // A GLB whose one buffer has byteLength 0 over a 4-byte BIN chunk: tinygltf indexes its empty copy.
    std::string json = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 0}]})";
    json.append((4 - json.size() % 4) % 4, ' ');
    const auto word = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string bin(4, '\0');
    const std::string glb = "glTF" + word(2) + word(std::uint32_t(12 + 8 + json.size() + 8 + bin.size())) + word(std::uint32_t(json.size())) +
                            "JSON" + json + word(std::uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
    writeText(dir.file("empty.glb"), glb);
    for (const std::string& command : {"info " + dir.file("empty.glb"), "render " + dir.file("empty.glb") + " -o " + dir.file("a.png")}) {
        const Outcome r = runCelray(command);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + dir.file("empty.glb") +
                                                       ": not a readable glTF file: a buffer or image holds no bytes (byteLength 0)"}));
        EXPECT_EQ(r.output.find("_M_range_check"), std::string::npos) << r.output;
    }
}

TEST(HostileValues, RangeMessagesAreTrueOfTheValueGiven) {
    TempDir dir;
    const std::string out = dir.file("c.png");
    // Each factor non-zero, their product under float's range.
    std::string scene = dir.file("scale.json");
    writeText(scene, R"({"objects": [{"mesh": ")" + cube() + R"(", "scale": [1e-20, 1e-20, 1e-20]}]})");
    Outcome r = runCelray("render " + scene + " -o " + out);
    EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + scene + ": objects[0].scale: is too small: the product of its factors underflows float"}));
    writeText(scene, R"({"objects": [{"mesh": ")" + cube() + R"(", "scale": [1, 0, 1]}]})");
    r = runCelray("render " + scene + " -o " + out);
    EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + scene + ": objects[0].scale: must be finite and non-zero"}));
    // A tiny negative near plane is named as given, not as std::to_string's "-0.000000".
    scene = dir.file("near.json");
    writeText(scene, R"({"camera": {"near": -1e-7}, "objects": [{"mesh": ")" + cube() + R"("}]})");
    r = runCelray("render " + scene + " -o " + out);
    EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: " + scene + ": camera: near must be > 0, got -1e-07"}));
    EXPECT_FALSE(fileExists(out));
}
