// --alpha, --color-space and --filter on the command line and as scene keys: the files render and
// raster write, and the errors of bad values (strict keys, one line naming the file and key).
#include <gtest/gtest.h>

#include <celray/image_file.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

const std::string kSize = " --size 96x72 ";

std::string sphereScene() { return sourceDir() + "/scenes/sphere_point.json"; }

// Counts of alpha values over an RGBA image: 0, 255, and in between.
struct AlphaCounts {
    int zero = 0, full = 0, fractional = 0;
};
AlphaCounts alphaCounts(const Image8& image) {
    AlphaCounts n;
    for (std::size_t k = 3; k < image.pixels.size(); k += 4) {
        const int a = image.pixels[k];
        (a == 0 ? n.zero : a == 255 ? n.full : n.fractional) += 1;
    }
    return n;
}

// The scene file with `image` replaced by the given JSON object.
std::string sceneWithImage(const TempDir& dir, const std::string& image) {
    const std::string path = dir.file("s.json");
    writeText(path, "{\"image\": " + image + ", \"objects\": [{\"mesh\": \"" + sourceDir() + "/scenes/meshes/sphere.ply\"}]}");
    return path;
}

}  // namespace

TEST(OutputOptions, AlphaInBothBackEndsIsCoverage) {
    TempDir dir;
    for (const char* command : {"render", "raster"}) {
        const std::string out = dir.file(std::string(command) + ".png");
        const Outcome run = runCelray(std::string(command) + " " + sphereScene() + kSize + "--samples 4 --alpha -o " + out);
        ASSERT_EQ(run.exitCode, 0) << run.output;
        const Image8 image = readImage8(out);
        ASSERT_EQ(image.channels, 4) << command;
        const AlphaCounts n = alphaCounts(image);
        EXPECT_GT(n.zero, 1000) << command;  // the background
        EXPECT_GT(n.full, 1000) << command;  // the sphere
        EXPECT_GT(n.fractional, 20) << command;   // its edge
        EXPECT_LT(n.fractional, 400) << command;  // only its edge
        // The corner is background: transparent, and no background colour composited in.
        for (int c = 0; c < 4; ++c) EXPECT_EQ(image.at(0, 0)[c], 0) << command;
    }
}

TEST(OutputOptions, SceneKeysAndOptionsAgree) {
    TempDir dir;
    const std::string keys = sceneWithImage(dir, R"({"width": 96, "height": 72, "samples": 3, "alpha": true, "colorSpace": "srgb",
        "filter": {"type": "gaussian", "width": 2.5}})");
    ASSERT_EQ(runCelray("render " + keys + " -o " + dir.file("keys.png")).exitCode, 0);
    const std::string plain = sceneWithImage(dir, R"({"width": 96, "height": 72, "samples": 3})");
    const Outcome run = runCelray("render " + plain + " --alpha --color-space srgb --filter gaussian:2.5 -o " + dir.file("options.png"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Image8 a = readImage8(dir.file("keys.png")), b = readImage8(dir.file("options.png"));
    EXPECT_EQ(a.channels, 4);
    EXPECT_EQ(a.pixels, b.pixels);
    ASSERT_EQ(runCelray("render " + plain + " -o " + dir.file("default.png")).exitCode, 0);
    EXPECT_NE(readImage8(dir.file("default.png")).pixels.size(), a.pixels.size());
}

TEST(OutputOptions, SrgbBrightensMidTones) {
    TempDir dir;
    ASSERT_EQ(runCelray("render " + sphereScene() + kSize + "-o " + dir.file("raw.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + sphereScene() + kSize + "--color-space srgb -o " + dir.file("srgb.png")).exitCode, 0);
    const Image8 raw = readImage8(dir.file("raw.png")), srgb = readImage8(dir.file("srgb.png"));
    ASSERT_EQ(raw.pixels.size(), srgb.pixels.size());
    // The curve lies above the identity on (0, 1): every byte at least the raw one.
    for (std::size_t k = 0; k < raw.pixels.size(); ++k) ASSERT_GE(int(srgb.pixels[k]), int(raw.pixels[k])) << k;
    const int mid = raw.pixels[std::size_t((36 * 96 + 48) * 3)];
    EXPECT_GT(int(srgb.pixels[std::size_t((36 * 96 + 48) * 3)]), mid);
}

TEST(OutputOptions, BadValuesAreOneLineErrors) {
    TempDir dir;
    const struct {
        const char* image;
        const char* expected;
    } cases[] = {
        {R"({"alpha": 1})", "image.alpha: expected true or false"},
        {R"({"colorSpace": "linear"})", "image.colorSpace: expected \"raw\" or \"srgb\", got \"linear\""},
        {R"({"filter": {"type": "lanczos"}})", "image.filter.type: expected \"box\", \"gaussian\" or \"blackman-harris\""},
        {R"({"filter": {"type": "gaussian", "width": 0.5}})", "image.filter.width: filter width 0.5 is outside [1, 16] pixels"},
        {R"({"filter": {"type": "box", "radius": 2}})", "image.filter.radius: unknown key"},
        {R"({"filter": "gaussian"})", "image.filter: expected an object"},
        {R"({"gamma": 2.2})", "image.gamma: unknown key"},
    };
    for (const auto& c : cases) {
        const std::string scene = sceneWithImage(dir, c.image);
        const Outcome run = runCelray("render " + scene + " -o " + dir.file("never.png"));
        EXPECT_EQ(run.exitCode, 1) << c.image << run.output;
        ASSERT_EQ(run.lines().size(), 1u) << c.image << run.output;
        EXPECT_NE(run.output.find(scene + ": " + c.expected), std::string::npos) << c.image << "\n" << run.output;
    }
    EXPECT_FALSE(fileExists(dir.file("never.png")));
    for (const char* option : {"--filter mitchell", "--filter gaussian:0", "--filter gaussian:wide", "--color-space acescg"}) {
        const Outcome run = runCelray("render " + sphereScene() + " " + option + " -o " + dir.file("never.png"));
        EXPECT_EQ(run.exitCode, 2) << option << run.output;
        EXPECT_NE(run.output.find(std::string(option).substr(0, std::string(option).find(' '))), std::string::npos) << run.output;
    }
    EXPECT_FALSE(fileExists(dir.file("never.png")));
}

TEST(OutputOptions, RasterNotesThatTheFilterIsTheTracers) {
    TempDir dir;
    const Outcome run = runCelray("raster " + sphereScene() + kSize + "--samples 2 --filter gaussian -o " + dir.file("r.png"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("image.filter applies to render"), std::string::npos) << run.output;
}
