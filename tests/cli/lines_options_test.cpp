// --lines and --line-width: feature lines from the command line, on any scene.
#include <gtest/gtest.h>

#include <celray/image_file.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

// Black pixels: the default line colour where a line covers the whole pixel (and the seed's N.V
// line, the same with or without feature lines).
int inkPixels(const Image8& image) {
    int n = 0;
    for (std::size_t k = 0; k + 2 < image.pixels.size(); k += std::size_t(image.channels))
        n += image.pixels[k] < 4 && image.pixels[k + 1] < 4 && image.pixels[k + 2] < 4;
    return n;
}

}  // namespace

TEST(LinesOptions, LinesAndWidthDrawWiderLinesOnAnyScene) {
    TempDir dir;
    const std::string scene = sourceDir() + "/scenes/sphere_point.json";
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 -o " + dir.file("off.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 --lines -o " + dir.file("two.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + scene + " --size 200x150 --line-width 6 -o " + dir.file("six.png")).exitCode, 0);
    const int off = inkPixels(readImage8(dir.file("off.png")));
    const int two = inkPixels(readImage8(dir.file("two.png")));
    const int six = inkPixels(readImage8(dir.file("six.png")));
    EXPECT_GT(two, off + 50) << "--lines draws the sphere's outline";
    EXPECT_GT(six - off, 2 * (two - off)) << "--line-width 6 draws it wider";
}

TEST(LinesOptions, AWidthOutOfRangeIsAUsageError) {
    const Outcome run = runCelray("render " + sourceDir() + "/scenes/smooth.json --line-width 0 -o never.png");
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find("--line-width"), std::string::npos) << run.output;
}
