// `celray raster`: the raster version from the command line, its timings, and its errors.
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
    Outcome r = runCelray("raster " + scene + " --gl-platform x11 -o " + out.file("r.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("celray: --gl-platform x11"), std::string::npos) << r.output;
    r = runCelray("raster " + scene + " --raster-shaders " + out.file("none") + " -o " + out.file("r.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("celray: " + out.file("none") + ": "), std::string::npos) << r.output;
    EXPECT_FALSE(fileExists(out.file("r.png")));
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

TEST(RasterCommand, EglDevicePlatformWorksOrSaysWhy) {
    TempDir out;
    const Outcome r =
        runCelray("raster " + sourceDir() + "/scenes/default.json --size 64x36 --gl-platform device -v -o " + out.file("r.png"));
    if (r.exitCode == 0) {
        EXPECT_NE(r.output.find("EGL device"), std::string::npos) << r.output;
    } else {
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find("celray: opengl: no headless OpenGL 3.3 core context"), std::string::npos) << r.output;
    }
}
