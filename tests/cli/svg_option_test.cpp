// celray render --svg FILE: the strokes beside the image, and the errors of a bad file name, all
// before anything is rendered or written.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string cubeScene(const TempDir& dir) {
    const std::string path = dir.file("cube.json");
    writeText(path, R"({"image": {"width": 160, "height": 120}, "camera": {"eye": [3, 2.5, 4], "target": [0, 0, 0], "fovy": 40},
        "lines": {"width": 1.5}, "objects": [{"mesh": ")" + sourceDir() + R"(/scenes/meshes/cube.ply"}]})");
    return path;
}

}  // namespace

TEST(SvgOption, WritesTheStrokesBesideTheImage) {
    TempDir dir;
    const Outcome run = runCelray("render " + cubeScene(dir) + " -o " + dir.file("c.png") + " --svg " + dir.file("c.svg") + " --threads 1");
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_TRUE(fileExists(dir.file("c.png")));
    const std::string svg = readAll(dir.file("c.svg"));
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("viewBox=\"0 0 160 120\""), std::string::npos);
    EXPECT_NE(svg.find("stroke-width=\"1.5\""), std::string::npos);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    // The same bytes with every thread.
    const Outcome again = runCelray("render " + cubeScene(dir) + " -o " + dir.file("d.png") + " --svg " + dir.file("d.svg"));
    ASSERT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(readAll(dir.file("d.svg")), svg);
}

TEST(SvgOption, BadFileNamesAreRefusedBeforeTheRender) {
    TempDir dir;
    const std::string scene = cubeScene(dir);
    const Outcome text = runCelray("render " + scene + " -o " + dir.file("c.png") + " --svg " + dir.file("c.txt"));
    EXPECT_EQ(text.exitCode, 2) << text.output;
    ASSERT_FALSE(text.lines().empty());
    EXPECT_EQ(text.lines().front(), "celray: --svg " + dir.file("c.txt") + ": the strokes are written as SVG; name the file .svg");
    const Outcome same = runCelray("render " + scene + " -o " + dir.file("c.svg") + " --svg " + dir.file("c.svg"));
    EXPECT_NE(same.exitCode, 0) << same.output;
    const std::string missing = dir.file("no/such/folder/c.svg");
    const Outcome folder = runCelray("render " + scene + " -o " + dir.file("c.png") + " --svg " + missing);
    EXPECT_EQ(folder.exitCode, 1) << folder.output;
    EXPECT_EQ(folder.lines(), (std::vector<std::string>{"celray: " + missing + ": the folder " + dir.file("no/such/folder") + " does not exist"}));
    EXPECT_FALSE(fileExists(dir.file("c.png")));
    EXPECT_FALSE(fileExists(dir.file("c.svg")));
}
