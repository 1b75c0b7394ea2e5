// `celray raster`: the raster version from the command line, its timings, and its errors.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>
#include "toon/raster/shader_sources.hpp"

using namespace celray;
using namespace celray::testing;

TEST(RasterCommand, WritesTheImageAndReportsTimesWithVerbose) {
    TempDir out;
    const Outcome r = runCelray("raster " + sourceDir() + "/scenes/default.json --size 320x180 -v -o " + out.file("r.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fileExists(out.file("r.png")));
    EXPECT_NE(r.output.find("draw"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("OpenGL"), std::string::npos) << r.output;
    const Image8 image = readImage8(out.file("r.png"));
    EXPECT_EQ(image.width, 320);
    EXPECT_EQ(image.height, 180);
}

TEST(RasterCommand, BadInputIsOneLineAndExitOne) {
    TempDir out;
    const std::string scene = sourceDir() + "/scenes/default.json";
    // A bad option value is a usage error: two lines, exit 2 (tests/cli/usage_errors_test.cpp).
    Outcome r = runCelray("raster " + scene + " --gl-platform x11 -o " + out.file("r.png"));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: --gl-platform x11: expected auto, device or surfaceless", "try: celray raster --help"}))
        << r.output;
    r = runCelray("raster " + scene + " --raster-shaders " + out.file("none") + " -o " + out.file("r.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("celray: " + out.file("none") + ": "), std::string::npos) << r.output;
    EXPECT_FALSE(fileExists(out.file("r.png")));
}

TEST(RasterCommand, ExrIsFloatRgbaAsTheTracerWritesIt) {
    // The two back ends' .exr files compare like for like: float RGBA (the raster's alpha is 1).
    TempDir out;
    const std::string scene = sourceDir() + "/scenes/default.json --size 64x36 -o ";
    Outcome r = runCelray("raster " + scene + out.file("r.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    r = runCelray("render " + scene + out.file("t.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* name : {"r.exr", "t.exr"}) {
        auto in = OIIO::ImageInput::open(out.file(name));
        ASSERT_TRUE(in) << name;
        EXPECT_EQ(in->spec().nchannels, 4) << name;
        EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT) << name;
        EXPECT_EQ(in->spec().alpha_channel, 3) << name;
    }
    const Image8 raster = readImage8(out.file("r.exr"));
    for (std::size_t i = 3; i < raster.pixels.size(); i += 4) ASSERT_EQ(raster.pixels[i], 255) << "alpha at " << i / 4;
    const Outcome help = runCelray("raster --help");
    EXPECT_NE(help.output.find("(.png .exr .tif .jpg)"), std::string::npos) << help.output;
}

TEST(RasterCommand, SyntaxErrorInAShaderShowsTheCompilerLog) {
    TempDir shaders, out;
    raster::writeSeedShaders(shaders.path());
    writeText(shaders.file("phong.frag"), "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0) }\n");
    const Outcome r = runCelray("raster " + sourceDir() + "/scenes/default.json --size 64x36 --raster-shaders " +
                                      shaders.path() + " -o " + out.file("r.png"));
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_NE(r.output.find("celray: " + shaders.file("phong.frag") + ": GLSL compile error"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("syntax error"), std::string::npos) << r.output;  // Mesa's own words, from the log
    EXPECT_FALSE(fileExists(out.file("r.png")));
}

// Debian's Mesa always offers the EGL device platform, with a software device where no GPU driver
// has one, so --gl-platform device must work. On the software device the rasteriser is the same
// llvmpipe as on the surfaceless platform, so the two images must be the same bytes.
TEST(RasterCommand, EglDevicePlatformRendersWhatSurfacelessDoes) {
    TempDir out;
    const std::string scene = sourceDir() + "/scenes/default.json --size 64x36 -v ";
    const Outcome device = runCelray("raster " + scene + "--gl-platform device -o " + out.file("device.png"));
    ASSERT_EQ(device.exitCode, 0) << device.output;
    EXPECT_NE(device.output.find("EGL device"), std::string::npos) << device.output;
    const Outcome surfaceless = runCelray("raster " + scene + "--gl-platform surfaceless -o " + out.file("surfaceless.png"));
    ASSERT_EQ(surfaceless.exitCode, 0) << surfaceless.output;
    EXPECT_NE(surfaceless.output.find("EGL surfaceless"), std::string::npos) << surfaceless.output;
    const Image8 a = readImage8(out.file("device.png")), b = readImage8(out.file("surfaceless.png"));
    ASSERT_EQ(a.width, 64);
    ASSERT_EQ(a.height, 36);
    if (device.output.find("(software)") != std::string::npos) {
        EXPECT_TRUE(a.pixels == b.pixels) << "the software device and surfaceless llvmpipe drew different images";
    } else {
        // A GPU: its own rounding, but the same picture (covered pixels are not the background).
        int covered = 0;
        for (std::size_t i = 0; i < a.pixels.size(); i += 3) covered += a.pixels[i] != b.pixels[0] || a.pixels[i + 1] != b.pixels[1];
        EXPECT_GT(covered, 64 * 36 / 10) << device.output;
    }
}
