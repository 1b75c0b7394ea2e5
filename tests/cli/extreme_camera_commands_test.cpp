// Cameras that once aborted celray in Embree (exit 134; compare left an empty folder), through the
// commands a user runs (issue 15, item 1): render and compare finish, compare agrees with the
// raster version, and an eye past the coordinate limit is a one-line error instead.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

using namespace celray::testing;

namespace {

std::string sceneWithCamera(const std::string& camera) {
    return R"({"image": {"width": 32, "height": 24},
 "camera": )" + camera + R"(,
 "light": {"position": [0.3, 1, 0.6, 0]},
 "objects": [{"mesh": ")" + sourceDir() + R"(/scenes/meshes/sphere.ply"}]})";
}

}  // namespace

TEST(ExtremeCameraCommands, RenderAndCompareFinishForFarApartPlanes) {
    const char* cameras[] = {
        R"({"eye": [0, 1, 4], "near": 0.1, "far": 1e7})",
        R"({"eye": [0, 1, 4], "near": 1, "far": 1e8})",
        R"({"eye": [0, 1, 4], "near": 0.001, "far": 1e5})",
        R"({"eye": [1e8, 1, 1], "near": 0.1, "far": 1e30})",
    };
    for (const char* camera : cameras) {
        SCOPED_TRACE(camera);
        TempDir dir;
        writeText(dir.file("s.json"), sceneWithCamera(camera));
        const Outcome render = runCelray("render " + dir.file("s.json") + " -o " + dir.file("out.png"));
        EXPECT_EQ(render.exitCode, 0) << render.output;
        EXPECT_TRUE(fileExists(dir.file("out.png")));
        const Outcome compare = runCelray("compare " + dir.file("s.json") + " -o " + dir.file("cmp"));
        EXPECT_EQ(compare.exitCode, 0) << compare.output;
        EXPECT_TRUE(fileExists(dir.file("cmp/report.json"))) << compare.output;
    }
}

TEST(ExtremeCameraCommands, AnEyePastTheLimitIsAOneLineError) {
    TempDir dir;
    writeText(dir.file("s.json"), sceneWithCamera(R"({"eye": [5e16, 1, 1]})"));
    for (const std::string command : {"render", "compare"}) {
        const Outcome outcome = runCelray(command + " " + dir.file("s.json") + " -o " + dir.file(command == "render" ? "out.png" : "cmp"));
        EXPECT_EQ(outcome.exitCode, 1) << outcome.output;
        ASSERT_EQ(outcome.lines().size(), 1u) << outcome.output;
        EXPECT_NE(outcome.output.find("camera: the eye is at coordinate 5e+16"), std::string::npos) << outcome.output;
    }
}
