// celray compare from the command line: its files, its exit status as a gate, user shaders, and
// bad input.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"
#include "toon/raster/shader_sources.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

nlohmann::json readJson(const std::string& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

std::string defaultScene() { return sourceDir() + "/scenes/default.json"; }

// The default scene with other toon numbers, meshes pointing back at the bundled ones.
std::string writeSceneWithToon(const TempDir& dir, const std::string& toon) {
    std::ifstream in(defaultScene());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string key = "\"toon\":   {\"preset\": \"seed\"}";
    const auto at = text.find(key);
    EXPECT_NE(at, std::string::npos);
    text.replace(at, key.size(), "\"toon\": " + toon);
    for (std::size_t p = 0; (p = text.find("\"meshes/", p)) != std::string::npos; p += 8)
        text.replace(p, 8, "\"" + sourceDir() + "/scenes/meshes/");
    const std::string path = dir.file("scene.json");
    writeText(path, text);
    return path;
}

}  // namespace

TEST(CompareCommand, DefaultSceneWritesEveryFileAndPasses) {
    TempDir out;
    const std::string folder = out.file("report");  // created by compare
    const Outcome r = runCelray("compare " + defaultScene() + " -v -o " + folder);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* file : {"raster.png", "trace.png", "diff.png", "side_by_side.png", "report.json", "report.html"})
        EXPECT_TRUE(fileExists(folder + "/" + file)) << file;
    EXPECT_NE(r.output.find("unexplained 0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("raster probe"), std::string::npos) << r.output;  // --verbose stages
    EXPECT_NE(r.output.find("compare took"), std::string::npos) << r.output;

    const nlohmann::json report = readJson(folder + "/report.json");
    EXPECT_TRUE(report["passed"].get<bool>());
    EXPECT_EQ(report["unexplained"].get<int>(), 0);
    EXPECT_GE(report["metrics"]["withinOneLevelFraction"].get<double>(), 0.999);
    std::size_t classes = 0;
    for (const auto& [name, count] : report["classes"].items()) classes += count.get<std::size_t>();
    EXPECT_EQ(classes, report["metrics"]["pixels"].get<std::size_t>());
    EXPECT_EQ(report["scene"]["width"].get<int>(), 1280);
    // The summary never rounds a share that is not all up to 100 % (at 1280x720 one pixel is 0.0001 %).
    const auto pixels = report["metrics"]["pixels"].get<std::size_t>();
    for (const char* what : {"identical", "withinOneLevel"}) {
        const std::string text = std::string(what) == "identical" ? " identical" : " within 1/255";
        if (report["metrics"][what].get<std::size_t>() < pixels)
            EXPECT_EQ(r.output.find("100.000 %" + text), std::string::npos) << r.output;
        else
            EXPECT_NE(r.output.find("100.000 %" + text), std::string::npos) << r.output;
    }

    const Image8 raster = readImage8(folder + "/raster.png");
    const Image8 side = readImage8(folder + "/side_by_side.png");
    EXPECT_EQ(raster.width, 1280);
    EXPECT_GT(side.width, 3 * 1280);
    EXPECT_GT(side.height, 720);  // the panels under a strip with their names
    EXPECT_LT(side.height, 720 + 100);
}

TEST(CompareCommand, AWrongThresholdInTheUsersRasterProgramExitsOne) {
    // The user's raster program is the seed's, with 0.2 written into it; the scene says 0.25, which
    // the tracer follows.
    TempDir dir;
    const std::string scene = writeSceneWithToon(dir, "{\"preset\": \"seed\", \"bandThreshold\": 0.25}");
    std::filesystem::create_directory(dir.file("shaders"));
    raster::writeSeedShaders(dir.file("shaders"));
    const Outcome r = runCelray("compare " + scene + " --raster-shaders " + dir.file("shaders") + " -o " + dir.file("out"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const nlohmann::json report = readJson(dir.file("out/report.json"));
    EXPECT_FALSE(report["passed"].get<bool>());
    EXPECT_GT(report["classes"]["unexplained"].get<int>(), 500);
    // With the built-in shaders the raster follows the scene's 0.25 too, and they agree again.
    const Outcome agree = runCelray("compare " + scene + " -o " + dir.file("out2"));
    EXPECT_EQ(agree.exitCode, 0) << agree.output;
}

TEST(CompareCommand, TraceSceneComparesTwoConfigurations) {
    TempDir dir;
    const std::string scene = writeSceneWithToon(dir, "{\"preset\": \"seed\", \"highlightThreshold\": 0.9}");
    const Outcome r = runCelray("compare " + defaultScene() + " --trace-scene " + scene + " -o " + dir.file("out"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const nlohmann::json report = readJson(dir.file("out/report.json"));
    EXPECT_NEAR(report["settings"]["traceToon"]["highlightThreshold"].get<double>(), 0.9, 1e-6);
    EXPECT_NEAR(report["settings"]["rasterToon"]["highlightThreshold"].get<double>(), 0.97, 1e-6);
    EXPECT_GT(report["unexplained"].get<int>(), 1000);
}

TEST(CompareCommand, AnAllRedShaderIsALargeDifference) {
    TempDir dir;
    std::filesystem::create_directory(dir.file("red"));
    raster::writeSeedShaders(dir.file("red"));
    writeText(dir.file("red/phong.frag"), "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n");
    const Outcome r = runCelray("compare " + defaultScene() + " --size 480x270 --raster-shaders " + dir.file("red") + " -o " + dir.file("out"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const nlohmann::json report = readJson(dir.file("out/report.json"));
    const auto& m = report["metrics"];
    EXPECT_GE(m["maxAbsDiff"].get<int>(), 200);
    EXPECT_LT(m["psnr"].get<double>(), 15.0);
    EXPECT_LT(m["identicalFraction"].get<double>(), 0.6);
    EXPECT_GT(report["classes"]["unexplained"].get<int>(), 480 * 270 / 3);
    EXPECT_DOUBLE_EQ(m["silhouetteIoU"].get<double>(), 0.0);  // red draws no line
    EXPECT_GT(m["coverageIoU"].get<double>(), 0.999);           // but the same geometry
    EXPECT_NE(report["raster"]["program"].get<std::string>().find(dir.file("red/phong.frag")), std::string::npos);
}

TEST(CompareCommand, ASyntaxErrorGivesTheCompilerLogAndNoReport) {
    TempDir dir;
    std::filesystem::create_directory(dir.file("bad"));
    raster::writeSeedShaders(dir.file("bad"));
    writeText(dir.file("bad/phong.vert"), "#version 330 core\nin vec3 vertexPosition\nvoid main() { gl_Position = vec4(vertexPosition, 1.0); }\n");
    const Outcome r = runCelray("compare " + defaultScene() + " --raster-shaders " + dir.file("bad") + " -o " + dir.file("out"));
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_NE(r.output.find("celray: " + dir.file("bad/phong.vert") + ": GLSL compile error"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("syntax error"), std::string::npos) << r.output;  // Mesa's log follows the line
    EXPECT_FALSE(fileExists(dir.file("out/report.json")));
}

TEST(CompareCommand, ShadowsOnAreReportedAsTheirOwnClass) {
    TempDir out;
    const Outcome r = runCelray("compare " + defaultScene() + " --size 640x360 --shadows -o " + out.path());
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("shadows are on"), std::string::npos) << r.output;
    const nlohmann::json report = readJson(out.file("report.json"));
    EXPECT_GT(report["classes"]["shadow"].get<int>(), 1000);
    EXPECT_TRUE(report["scene"]["shadows"].get<bool>());
}

TEST(CompareCommand, BadInputIsOneClearLineAndExitOne) {
    TempDir dir;
    writeText(dir.file("file"), "x");
    struct Case {
        std::string arguments, expected;
        int exit = 1;  // 2: a usage error (a bad option value), two lines (tests/cli/usage_errors_test.cpp)
    };
    const std::vector<Case> cases = {
        {"compare " + dir.file("missing.json") + " -o " + dir.file("o1"), "celray: " + dir.file("missing.json") + ": "},
        {"compare " + defaultScene() + " -o " + dir.file("file"), "celray: " + dir.file("file") + ": exists and is not a folder"},
        {"compare " + defaultScene() + " -o " + dir.file("no/such/folder"), "celray: " + dir.file("no/such/folder") + ": the folder"},
        {"compare " + defaultScene() + " --gl-platform wayland -o " + dir.file("o2"), "celray: --gl-platform wayland", 2},
        {"compare " + defaultScene() + " --raster-shaders " + dir.file("nowhere") + " -o " + dir.file("o3"), "celray: " + dir.file("nowhere") + ": "},
        {"compare " + defaultScene() + " --tolerance 300 -o " + dir.file("o4"), "celray: --tolerance 300: expected 0..255 levels", 2},
        {"compare " + defaultScene() + " --size 64x64 --trace-scene " + defaultScene() + " -o " + dir.file("o5"), ""},
    };
    for (const Case& c : cases) {
        const Outcome r = runCelray(c.arguments);
        if (c.expected.empty()) {  // --size applies to both scenes: this one is fine
            EXPECT_EQ(r.exitCode, 0) << c.arguments << "\n" << r.output;
            continue;
        }
        EXPECT_EQ(r.exitCode, c.exit) << c.arguments << "\n" << r.output;
        EXPECT_EQ(r.lines().size(), c.exit == 2 ? 2u : 1u) << c.arguments << "\n" << r.output;
        EXPECT_EQ(r.signal, 0) << c.arguments;
        EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.arguments << "\n" << r.output;
    }
}
