// Start-up stays free of OpenImageIO and EGL: `celray --version` and a render to PNG load neither
// (the dynamic loader's own record says so, so linking either again fails here), a render to EXR
// loads the image module on demand, raster loads EGL, and a missing or broken module is one line
// naming it, only when needed.
#include <string>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray::testing;

namespace {

std::string defaultScene() { return sourceDir() + "/scenes/default.json"; }

// Runs celray with the loader listing every file it maps (LD_DEBUG=files, glibc), to stderr.
Outcome runListingLoads(const std::string& arguments) { return runShell("LD_DEBUG=files exec \"$CELRAY\" " + arguments); }

bool loaded(const Outcome& r, const std::string& library) { return r.output.find("file=" + library) != std::string::npos; }

}  // namespace

TEST(StartUp, VersionNamesEveryLibrary) {
    const Outcome r = runCelray("--version");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* library : {"Embree 3.", "OpenImageIO 2.", "OpenMesh ", "oneTBB 20", "libspng 0.", "zlib 1.", "EGL"})
        EXPECT_NE(r.output.find(library), std::string::npos) << library << " in: " << r.output;
}

TEST(StartUp, VersionAndAPngRenderLoadNoOpenImageIO) {
    TempDir dir;
    const Outcome version = runListingLoads("--version");
    ASSERT_EQ(version.exitCode, 0) << version.output;
    ASSERT_TRUE(loaded(version, "libembree3")) << "the loader's record is not there to check:\n" << version.output;
    EXPECT_FALSE(loaded(version, "libOpenImageIO")) << version.output;
    EXPECT_FALSE(loaded(version, "libcelray_oiio")) << version.output;
    EXPECT_FALSE(loaded(version, "libEGL")) << version.output;

    const Outcome render = runListingLoads("render " + defaultScene() + " --size 64x36 -o " + dir.file("a.png"));
    ASSERT_EQ(render.exitCode, 0) << render.output;
    EXPECT_TRUE(fileExists(dir.file("a.png")));
    EXPECT_FALSE(loaded(render, "libOpenImageIO")) << render.output;
    EXPECT_FALSE(loaded(render, "libcelray_oiio")) << render.output;
    EXPECT_FALSE(loaded(render, "libEGL")) << render.output;
}

TEST(StartUp, OnlyTheRasterVersionLoadsEgl) {
    TempDir dir;
    const Outcome r = runListingLoads("raster " + defaultScene() + " --size 64x36 -o " + dir.file("r.png"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(loaded(r, "libEGL.so.1")) << r.output;
    EXPECT_FALSE(loaded(r, "libOpenImageIO")) << r.output;
}

TEST(StartUp, AnExrRenderLoadsTheImageModuleOnDemand) {
    TempDir dir;
    const Outcome r = runListingLoads("render " + defaultScene() + " --size 64x36 -o " + dir.file("a.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(loaded(r, "libOpenImageIO")) << r.output;
    EXPECT_NE(r.output.find("libcelray_oiio.so"), std::string::npos) << r.output;
    EXPECT_EQ(celray::readImage8(dir.file("a.exr")).width, 64);
}

TEST(StartUp, AMissingModuleIsOneLineNamingItAndOnlyWhenNeeded) {
    TempDir dir;
    const std::string missing = dir.file("nowhere/libcelray_oiio.so");
    const Outcome exr = runShell("CELRAY_IMAGE_MODULE=" + missing + " exec \"$CELRAY\" render " + defaultScene() +
                                 " --size 64x36 -o " + dir.file("a.exr"));
    EXPECT_EQ(exr.exitCode, 1) << exr.output;
    ASSERT_EQ(exr.lines().size(), 1u) << exr.output;
    EXPECT_EQ(exr.lines()[0].rfind("celray: " + dir.file("a.exr") + ": the image module ", 0), 0u) << exr.output;
    EXPECT_NE(exr.output.find(missing), std::string::npos) << exr.output;
    EXPECT_FALSE(fileExists(dir.file("a.exr")));
    // PNG needs no module.
    const Outcome png = runShell("CELRAY_IMAGE_MODULE=" + missing + " exec \"$CELRAY\" render " + defaultScene() +
                                 " --size 64x36 -o " + dir.file("a.png"));
    EXPECT_EQ(png.exitCode, 0) << png.output;
    EXPECT_EQ(png.output, "");
    EXPECT_TRUE(fileExists(dir.file("a.png")));
}

TEST(StartUp, ABrokenModuleIsOneLineNamingIt) {
    TempDir dir;
    const std::string broken = dir.file("libcelray_oiio.so");
    writeText(broken, "not a shared object\n");
    const Outcome r = runShell("CELRAY_IMAGE_MODULE=" + broken + " exec \"$CELRAY\" render " + defaultScene() +
                               " --size 64x36 -o " + dir.file("a.tif"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_NE(r.output.find(broken + " cannot be loaded"), std::string::npos) << r.output;
    EXPECT_FALSE(fileExists(dir.file("a.tif")));
}
