// --weld and --smooth-angle from the command line: the flat-shaded cube modelling tools write (8
// positions, one normal per face) shows three faces in three bands in both back ends, the scene's
// "weld"/"smoothAngle" give the same picture as the flags, info counts the welded vertices, and bad
// angles are one-line usage errors naming the option.
#include <map>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <celray/image_file.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

// A cube from -1 to 1 as modelling tools export it: 8 shared positions, one normal per face.
const char* kFlatCubeObj =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
    "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
    "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
    "f 4//4 8//4 7//4 3//4\nf 1//5 5//5 8//5 4//5\nf 2//6 3//6 7//6 6//6\n";

// Seen from the +x +y +z side; a directional light whose N.L is about 0.89 on +x (the highlight,
// above 0.8), 0.44 on +y (the mid band) and 0.10 on +z (the low band).
std::string cubeScene(const TempDir& dir, const std::string& objectKeys) {
    writeText(dir.file("cube.obj"), kFlatCubeObj);
    const std::string path = dir.file("cube" + std::to_string(objectKeys.size()) + ".json");
    writeText(path, R"({"image": {"width": 160, "height": 120, "background": [0.82, 0.85, 0.88]},
        "camera": {"eye": [4, 3.4, 5], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 35},
        "light": {"position": [0.9, 0.45, 0.1, 0]},
        "toon": {"preset": "seed", "lighting": "point", "bandThreshold": 0.3, "highlightThreshold": 0.8},
        "objects": [{"mesh": "cube.obj", "material": {"diffuseColor": [0.8, 0.4, 0.2], "ambientColor": [0.1, 0.05, 0.02]})" +
                         objectKeys + "}]}");
    return path;
}

// Colours covering at least 3 % of the image, the background among them.
int largeColourRegions(const Image8& image) {
    std::map<std::tuple<int, int, int>, int> counts;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            ++counts[{p[0], p[1], p[2]}];
        }
    int regions = 0;
    for (const auto& [colour, n] : counts) regions += n * 100 >= 3 * image.width * image.height;
    return regions;
}

}  // namespace

TEST(WeldOptions, WeldedFlatCubeShowsThreeBandsInBothBackEnds) {
    TempDir dir;
    const std::string scene = cubeScene(dir, "");
    const std::string flags = " --weld --smooth-angle 30";
    ASSERT_EQ(runCelray("render " + scene + flags + " -o " + dir.file("trace.png")).exitCode, 0);
    ASSERT_EQ(runCelray("raster " + scene + flags + " -o " + dir.file("raster.png")).exitCode, 0);
    EXPECT_EQ(largeColourRegions(readImage8(dir.file("trace.png"))), 4);  // background and three faces
    EXPECT_EQ(largeColourRegions(readImage8(dir.file("raster.png"))), 4);
    const Outcome compared = runCelray("compare " + scene + flags + " -o " + dir.file("report"));
    EXPECT_EQ(compared.exitCode, 0) << compared.output;
    EXPECT_NE(compared.output.find("unexplained 0"), std::string::npos) << compared.output;
    // --recompute-normals after the weld smooths the cube's corners: the faces no longer flat.
    ASSERT_EQ(runCelray("render " + scene + " --weld --recompute-normals -o " + dir.file("round.png")).exitCode, 0);
    EXPECT_LT(largeColourRegions(readImage8(dir.file("round.png"))), 4);
}

TEST(WeldOptions, SceneKeysGiveTheSamePictureAsTheFlags) {
    TempDir dir;
    ASSERT_EQ(runCelray("render " + cubeScene(dir, "") + " --weld --smooth-angle 30 -o " + dir.file("flags.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + cubeScene(dir, R"(, "weld": true, "smoothAngle": 30)") + " -o " + dir.file("keys.png")).exitCode, 0);
    // The object's 30 degrees beat the command line's 100.
    ASSERT_EQ(runCelray("render " + cubeScene(dir, R"(, "weld": true, "smoothAngle": 30.0)") + " --smooth-angle 100 -o " +
                        dir.file("override.png"))
                  .exitCode,
              0);
    const Image8 flags = readImage8(dir.file("flags.png"));
    EXPECT_EQ(flags.pixels, readImage8(dir.file("keys.png")).pixels);
    EXPECT_EQ(flags.pixels, readImage8(dir.file("override.png")).pixels);
}

TEST(WeldOptions, InfoCountsTheWeldedMesh) {
    TempDir dir;
    // A square of two triangles stored one vertex per corner.
    writeText(dir.file("split.ply"),
              "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n1 1 0\n0 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 3 4 5\n");
    const Outcome plain = runCelray("info " + dir.file("split.ply") + " --json");
    const Outcome welded = runCelray("info " + dir.file("split.ply") + " --weld --json");
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    ASSERT_EQ(welded.exitCode, 0) << welded.output;
    EXPECT_EQ(nlohmann::json::parse(plain.output.substr(plain.output.find('{')))["vertices"], 6);
    EXPECT_EQ(nlohmann::json::parse(welded.output.substr(welded.output.find('{')))["vertices"], 4);
}

TEST(WeldOptions, BadAnglesAreOneLineUsageErrors) {
    TempDir dir;
    const std::string scene = cubeScene(dir, "");
    for (const char* bad : {"-1", "180.5", "nan", "abc"}) {
        // Every command checks before it loads anything; render and info stand for the rest.
        for (const char* command : {"render", "info"}) {
            const bool info = std::string(command) == "info";
            const Outcome r = runCelray(std::string(command) + " " + (info ? dir.file("cube.obj") : scene) + " --smooth-angle " + bad +
                                        (info ? "" : " -o " + dir.file("x.png")));
            EXPECT_NE(r.exitCode, 0) << command << " " << bad;
            EXPECT_NE(r.output.find("--smooth-angle"), std::string::npos) << command << " " << bad << ": " << r.output;
        }
    }
    for (const char* command : {"raster", "compare", "bench"}) {
        const bool bench = std::string(command) == "bench";
        const Outcome r = runCelray(std::string(command) + " " + scene + " --smooth-angle -1" + (bench ? "" : " -o " + dir.file("x.png")));
        EXPECT_NE(r.exitCode, 0) << command;
        // One line saying what is wrong (the usage hint follows on its own line).
        EXPECT_EQ(r.output.rfind("celray: --smooth-angle -1: expected degrees from 0 to 180\n", 0), 0u) << command << ": " << r.output;
    }
    EXPECT_FALSE(fileExists(dir.file("x.png")));
}
