// Golden images: every bundled scene, traced and rastered with its own settings at its own size,
// against its reference image in scenes/images/golden, and the README's pictures against what
// tests/golden/regenerate.sh would write today. A change that shifts every back end the same way
// (which the raster-vs-trace comparison cannot see) fails here, and a README picture cannot go stale.
// The thresholds and the measurements behind them: tests/golden/README.md.
//
// The renders go through the library (what the command line calls, without a process per image);
// GoldenImages.EveryBundledSceneHasItsGoldens and the README checks tie it to the command's files.
// CELRAY_GOLDEN_ROOT=DIR compares against DIR (laid out as scenes/images) instead: for measuring
// run-to-run differences and for checking that a perturbed golden fails.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/golden/golden_compare.hpp"
#include "tests/support/test_support.hpp"
#include <celray/compare.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>
#include <celray/raster.hpp>
#include <celray/scene_file.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::golden;
using namespace celray::testing;
namespace fs = std::filesystem;

namespace {

// The tracer is deterministic and its AVX-512/AVX2/baseline lane kernels are bit-identical to the
// scalar shader (tests/tracer/packet_shading_matches_scalar_test): nothing may differ.
Threshold traceThreshold(int, int) { return {0, 0, 0}; }

// llvmpipe is identical run to run, for any thread count and with AVX2 or AVX-512, but it compiles
// the shaders for the CPU it runs on: with only SSE (GALLIUM_OVERRIDE_CPU_CAPS=sse4.1, nosse) up to
// 43 of 921600 pixels (0.005 %) differ, by 1-2 levels but for at most 4 (a value on a band or line
// threshold, which jumps up to 199/255). Allowed: 0.05 % of the pixels, all but 0.002 % of them by
// at most 2/255 (460 and 18 pixels at 1280x720). Nudging bandThreshold by 0.002 moves 113 pixels by
// 30/255 and the light by 0.01 moves 24256 (tests/golden/README.md).
constexpr double kRasterDiffering = 0.0005;
constexpr int kRasterLevel = 2;
constexpr double kRasterOutliers = 0.00002;
Threshold rasterThreshold(int width, int height) {
    return {pixelsFromFraction(kRasterDiffering, width, height), kRasterLevel, pixelsFromFraction(kRasterOutliers, width, height)};
}

std::string goldenRoot() {
    if (const char* root = std::getenv("CELRAY_GOLDEN_ROOT"); root && *root) return root;
    return sourceDir() + "/scenes/images";
}

std::string regenerateCommand() { return "cd " + sourceDir() + " && tests/golden/regenerate.sh " GOLDEN_BUILD_DIR; }

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::stringstream stream(text);
    for (std::string part; std::getline(stream, part, separator);)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

// The scenes CMake globbed (a new scene re-runs CMake, so CTest lists its cases), sorted.
std::vector<std::string> compiledScenes() {
    std::vector<std::string> scenes = split(GOLDEN_SCENES, ',');
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

std::vector<std::string> scenesOnDisk() {
    std::vector<std::string> scenes;
    for (const auto& entry : fs::directory_iterator(sourceDir() + "/scenes"))
        if (entry.path().extension() == ".json") scenes.push_back(entry.path().stem().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

Scene bundledScene(const std::string& name) { return loadScene(sourceDir() + "/scenes/" + name + ".json"); }

// The goldens are llvmpipe's whatever GPU the machine has (a GPU driver rounds differently), as in
// regenerate.sh. Set before the first EGL call of the process.
void useSoftwareGl() {
    setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
}

RasterOptions softwareRaster() {
    useSoftwareGl();
    RasterOptions options;
    options.platform = GlPlatform::Surfaceless;
    return options;
}

// `celray render SCENE -o X.png`: the scene's own settings, 8-bit as the PNG holds it.
Image8 traced(const Scene& scene) { return toImage8(render(scene), 3); }
Image8 rastered(const Scene& scene) { return toImage8(renderRaster(scene, softwareRaster()), 3); }

// Compares `actual` with goldenRoot()/relative. On a failure (a missing golden included) the render
// is written to the build folder's golden/actual/relative for a look, and the message names it.
void expectMatchesGolden(const std::string& relative, const Image8& actual, const Threshold& threshold) {
    const std::string goldenPath = goldenRoot() + "/" + relative;
    const fs::path actualPath = fs::path(GOLDEN_ACTUAL_DIR) / relative;
    std::error_code ec;
    fs::remove(actualPath, ec);  // the folder holds only the current failures
    const auto keepActual = [&] {
        fs::create_directories(actualPath.parent_path());
        writeImage(actual, actualPath.string());
    };
    if (!fs::exists(goldenPath)) {
        keepActual();
        ADD_FAILURE() << goldenPath << ": missing golden image.\n  the render is at " << actualPath.string()
                      << "\n  create the goldens with\n    " << regenerateCommand();
        return;
    }
    const Image8 golden = readImage8(goldenPath);
    const ImageDifference d = diffImages(golden, actual);
    // The measured numbers, on record in the test log (tests/golden/README.md quotes them).
    if (d.sameShape)
        std::printf("golden %s: %zu of %zu pixels differ, %zu by more than %d/255, max %d/255 (allowed: %s)\n", relative.c_str(),
                    d.differing, d.pixels, d.over(threshold.maxLevel), threshold.maxLevel, d.maxLevel, threshold.describe().c_str());
    if (d.within(threshold)) return;
    keepActual();
    ADD_FAILURE() << failureMessage(goldenPath, golden, actual, d, threshold, actualPath.string(), regenerateCommand());
}

Image8 solid(int width, int height, std::uint8_t value) {
    Image8 image;
    image.width = width;
    image.height = height;
    image.channels = 3;
    image.pixels.assign(std::size_t(width) * height * 3, value);
    return image;
}

}  // namespace

// --- the comparison itself, on hand-made images ---

TEST(GoldenCompare, IdenticalImagesPassEvenTheTightestThreshold) {
    const Image8 a = solid(8, 6, 100);
    const ImageDifference d = diffImages(a, a);
    EXPECT_TRUE(d.sameShape);
    EXPECT_EQ(d.pixels, 48u);
    EXPECT_EQ(d.differing, 0u);
    EXPECT_EQ(d.maxLevel, 0);
    EXPECT_TRUE(d.within(Threshold{0, 0, 0}));
}

TEST(GoldenCompare, OnePixelOffByThreeFailsWithTheCountAndWhere) {
    const Image8 golden = solid(8, 6, 100);
    Image8 actual = golden;
    actual.at(5, 2)[1] = 103;  // one channel of one pixel
    const ImageDifference d = diffImages(golden, actual);
    EXPECT_EQ(d.differing, 1u);
    EXPECT_EQ(d.maxLevel, 3);
    EXPECT_EQ(d.worstX, 5);
    EXPECT_EQ(d.worstY, 2);
    EXPECT_EQ(d.over(2), 1u);
    EXPECT_EQ(d.over(3), 0u);
    EXPECT_FALSE(d.within(Threshold{0, 0, 0}));
    EXPECT_FALSE(d.within(Threshold{10, 2, 0}));  // the count is allowed, the size of the difference is not
    EXPECT_TRUE(d.within(Threshold{1, 3, 0}));
    EXPECT_TRUE(d.within(Threshold{1, 2, 1}));     // or it is one outlier allowed
}

TEST(GoldenCompare, ToleranceBoundsHowManyHowFarAndTheOutliers) {
    const Image8 golden = solid(100, 100, 50);
    Image8 actual = golden;
    for (int x = 0; x < 5; ++x) actual.at(x, 7)[0] = 52;  // five pixels off by 2, as llvmpipe rounding might
    const ImageDifference d = diffImages(golden, actual);
    EXPECT_EQ(d.differing, 5u);
    EXPECT_EQ(d.maxLevel, 2);
    const Threshold threshold{5, 2, 1};
    EXPECT_TRUE(d.within(threshold));
    EXPECT_FALSE(d.within(traceThreshold(100, 100)));
    Image8 sixth = actual;
    sixth.at(9, 9)[2] = 49;  // a sixth differing pixel is one too many
    EXPECT_FALSE(diffImages(golden, sixth).within(threshold));
    Image8 jumps = golden;
    jumps.at(3, 3)[0] = 200;  // one pixel a band away: the one outlier allowed
    EXPECT_TRUE(diffImages(golden, jumps).within(threshold));
    jumps.at(4, 4)[0] = 0;    // a second is not
    EXPECT_FALSE(diffImages(golden, jumps).within(threshold));
}

TEST(GoldenCompare, RasterThresholdIsTheStatedShareOfTheImage) {
    const Threshold hd = rasterThreshold(1280, 720);
    EXPECT_EQ(hd.maxDiffering, 460u);  // 0.05 %
    EXPECT_EQ(hd.maxLevel, 2);
    EXPECT_EQ(hd.maxOutliers, 18u);    // 0.002 %
    const Threshold trace = traceThreshold(1280, 720);
    EXPECT_EQ(trace.maxDiffering, 0u);
    EXPECT_EQ(trace.maxOutliers, 0u);
}

TEST(GoldenCompare, AnotherSizeOrChannelCountFails) {
    const Image8 golden = solid(8, 6, 0);
    EXPECT_FALSE(diffImages(golden, solid(6, 8, 0)).within(Threshold{1000, 255, 1000}));
    Image8 rgba = solid(8, 6, 0);
    rgba.channels = 4;
    rgba.pixels.resize(8 * 6 * 4);
    EXPECT_FALSE(diffImages(golden, rgba).within(Threshold{1000, 255, 1000}));
}

TEST(GoldenCompare, MessageNamesTheFileTheCountTheMaximumAndTheCommand) {
    const Image8 golden = solid(10, 10, 0);
    Image8 actual = golden;
    actual.at(1, 1)[0] = 3;
    actual.at(2, 1)[2] = 9;
    const ImageDifference d = diffImages(golden, actual);
    const std::string message = failureMessage("scenes/images/golden/x.png", golden, actual, d, Threshold{0, 0, 0},
                                               "/build/actual/x.png", "tests/golden/regenerate.sh build");
    EXPECT_NE(message.find("scenes/images/golden/x.png: 2 of 100 pixels (2.0000 %) differ"), std::string::npos) << message;
    EXPECT_NE(message.find("2 of them by more than 0/255, max difference 9/255 at (2, 1)"), std::string::npos) << message;
    EXPECT_NE(message.find("/build/actual/x.png"), std::string::npos) << message;
    EXPECT_NE(message.find("tests/golden/regenerate.sh build"), std::string::npos) << message;
    const std::string sized = failureMessage("g.png", golden, solid(4, 4, 0), diffImages(golden, solid(4, 4, 0)),
                                             Threshold{0, 0, 0}, "a.png", "regen");
    EXPECT_NE(sized.find("the golden is 10x10x3, the render 4x4x3"), std::string::npos) << sized;
}

// --- every bundled scene ---

class GoldenScene : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenScene, TracedImageMatchesItsGolden) {
    const Scene scene = bundledScene(GetParam());
    const Image8 image = traced(scene);
    expectMatchesGolden("golden/" + GetParam() + ".png", image, traceThreshold(image.width, image.height));
}

TEST_P(GoldenScene, RasterImageMatchesItsGolden) {
    const Scene scene = bundledScene(GetParam());
    const Image8 image = rastered(scene);
    expectMatchesGolden("golden/" + GetParam() + "_raster.png", image, rasterThreshold(image.width, image.height));
}

INSTANTIATE_TEST_SUITE_P(GoldenImages, GoldenScene, ::testing::ValuesIn(compiledScenes()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });

TEST(GoldenImages, EveryBundledSceneHasItsGoldens) {
    const std::vector<std::string> scenes = scenesOnDisk();
    ASSERT_FALSE(scenes.empty());
    EXPECT_EQ(scenes, compiledScenes()) << "scenes/*.json changed since CMake ran: build again (ninja re-runs CMake)";
    std::set<std::string> expected;
    for (const std::string& name : scenes) {
        for (const std::string& file : {name + ".png", name + "_raster.png"}) {
            expected.insert(file);
            if (!fs::exists(goldenRoot() + "/golden/" + file))
                ADD_FAILURE() << goldenRoot() << "/golden/" << file << ": missing golden image; create it with\n    " << regenerateCommand();
        }
    }
    // A golden whose scene is gone would never be checked again.
    if (fs::is_directory(goldenRoot() + "/golden")) {
        for (const auto& entry : fs::directory_iterator(goldenRoot() + "/golden")) {
            if (!expected.count(entry.path().filename().string()))
                ADD_FAILURE() << entry.path().string() << ": no scene of that name; regenerate to remove it:\n    " << regenerateCommand();
        }
    }
}

// --- the README's pictures are what regenerate.sh would write today ---

TEST(GoldenImages, ReadmeDefaultPictureIsCurrent) {
    const Image8 image = traced(bundledScene("default"));
    expectMatchesGolden("default.png", image, traceThreshold(image.width, image.height));
}

// celray render scenes/default.json --lines --shadows: the seed look with feature lines.
TEST(GoldenImages, ReadmeDefaultWithLinesPictureIsCurrent) {
    Scene scene = bundledScene("default");
    scene.lines.enabled = true;
    scene.shadows = true;
    const Image8 image = traced(scene);
    expectMatchesGolden("default_lines.png", image, traceThreshold(image.width, image.height));
}

TEST(GoldenImages, ReadmeSideBySidePictureIsCurrent) {
    CompareOptions options;
    options.raster = softwareRaster();
    const CompareResult result = compare(bundledScene("default"), options);
    EXPECT_NE(result.run.device.find("llvmpipe"), std::string::npos)
        << "the goldens are llvmpipe's, this ran on " << result.run.device;
    // raster | trace | diff: the raster panel may be off by the raster threshold, and each pixel
    // off there may change class in the diff panel, whose colours are far apart. The trace panel is
    // what ReadmeDefaultPictureIsCurrent checks exactly.
    const Threshold panel = rasterThreshold(result.trace.width, result.trace.height);
    const Threshold threshold{2 * panel.maxDiffering, panel.maxLevel, panel.maxOutliers + panel.maxDiffering};
    expectMatchesGolden("compare_side_by_side.png", result.sideBySide, threshold);
}
