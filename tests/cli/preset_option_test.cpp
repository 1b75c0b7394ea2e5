// --preset with the general toon model's presets: cel also turns the feature lines on; an
// unknown name lists the known ones; a bad ramp file is a one-line error naming the file.
#include <fstream>

#include <gtest/gtest.h>

#include <celray/image_file.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

int inkPixels(const Image8& image) {
    int n = 0;
    for (std::size_t k = 0; k + 2 < image.pixels.size(); k += std::size_t(image.channels))
        n += image.pixels[k] < 4 && image.pixels[k + 1] < 4 && image.pixels[k + 2] < 4;
    return n;
}

}  // namespace

TEST(PresetOption, CelDrawsFeatureLinesAndLooksOtherThanTheSeed) {
    TempDir dir;
    const std::string scene = sourceDir() + "/scenes/sphere_point.json";
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 --preset seed -o " + dir.file("seed.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 --preset cel -o " + dir.file("cel.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 --preset soft -o " + dir.file("soft.png")).exitCode, 0);
    const Image8 seed = readImage8(dir.file("seed.png")), cel = readImage8(dir.file("cel.png")), soft = readImage8(dir.file("soft.png"));
    EXPECT_NE(seed.pixels, cel.pixels);
    EXPECT_NE(seed.pixels, soft.pixels);
    // cel turns the N.V line off and the outline on: ink where the sphere meets the background.
    EXPECT_GT(inkPixels(cel), 50);
}

TEST(PresetOption, AnUnknownPresetNamesTheKnownOnes) {
    const Outcome run = runCelray("render " + sourceDir() + "/scenes/smooth.json --preset toon -o never.png");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("seed, point, cel, soft"), std::string::npos) << run.output;
}

TEST(PresetOption, AMissingRampFileIsOneLineNamingIt) {
    TempDir dir;
    std::ofstream(dir.file("s.json")) << R"({"toon": {"ramp": "nothere.png"}, "objects": [{"mesh": ")" << sourceDir()
                                      << R"(/scenes/meshes/sphere.ply"}]})";
    const Outcome run = runCelray("render " + dir.file("s.json") + " --size 64x48 -o " + dir.file("o.png"));
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("nothere.png"), std::string::npos) << run.output;
    EXPECT_EQ(run.lines().size(), 1u) << run.output;
}
