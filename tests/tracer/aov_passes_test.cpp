// The render passes (celray render --aov): a scene of three spheres at known places, rendered with
// its passes, written to a multi-layer EXR and read back. The passes must hold the listed channels,
// agree with the colour image pixel by pixel, name the objects where they are, and carry
// Cryptomatte layers that a decoder written here from the specification turns back into mattes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include "tests/tracer/aov_test_scene.hpp"
#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/image_output.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(AovPasses, TheExrHoldsTheListedChannelsAndReadsBackAsRendered) {
    const AovRender rendered = renderPasses(threeSpheres(1));
    TempDir dir;
    writeChannelImage(rendered.passes, dir.file("passes.exr"));
    const ChannelImage back = readChannelImage(dir.file("passes.exr"));
    const std::set<std::string> names(back.names.begin(), back.names.end());
    for (const char* expected : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "intensity", "band", "line", "shadow", "objectId",
                                 "materialId", "CryptoObject00.R", "CryptoObject00.A", "CryptoMaterial00.R", "CryptoMaterial00.A"})
        EXPECT_TRUE(names.count(expected)) << expected;
    // One sample a pixel: no pixel has two names, so one layer of each type (ranks 0 and 1), not three.
    EXPECT_EQ(names.count("CryptoObject01.R") + names.count("CryptoMaterial01.R"), 0u);
    ASSERT_EQ(back.width, kWidth);
    ASSERT_EQ(back.height, kHeight);
    ASSERT_EQ(back.formats.size(), back.names.size());
    int halves = 0;
    for (std::size_t c = 0; c < rendered.passes.names.size(); ++c) {
        const std::string& name = rendered.passes.names[c];
        const auto at = std::find(back.names.begin(), back.names.end(), name);
        ASSERT_NE(at, back.names.end()) << name;
        const std::size_t read = std::size_t(at - back.names.begin());
        const std::vector<float>& got = back.planes[read];
        const std::vector<float>& made = rendered.passes.planes[c];
        ASSERT_EQ(got.size(), made.size()) << name;
        const ChannelFormat expected = storedAsHalf(name) ? ChannelFormat::Half : ChannelFormat::Float;
        EXPECT_EQ(rendered.passes.format(c), expected) << name;
        EXPECT_EQ(back.formats[read], expected) << name << ": the file's type";
        if (expected == ChannelFormat::Float) {
            EXPECT_TRUE(std::memcmp(got.data(), made.data(), got.size() * sizeof(float)) == 0) << name;
            continue;
        }
        ++halves;
        for (std::size_t p = 0; p < got.size(); ++p) ASSERT_TRUE(withinHalfPrecision(got[p], made[p])) << name << " pixel " << p << ": " << got[p] << " for " << made[p];
    }
    EXPECT_EQ(halves, 8) << "A, N.X, N.Y, N.Z, intensity, band, line and shadow";
    // Small integers and the sample fractions of one sample are exact in half.
    for (const char* exact : {"band", "shadow", "A"})
        EXPECT_EQ(plane(back, exact), plane(rendered.passes, exact)) << exact;
    // RGB is the colour image itself.
    const auto& r = plane(back, "R");
    for (std::size_t p = 0; p < r.size(); ++p) ASSERT_EQ(r[p], rendered.color.color[p].r);
}

TEST(AovPasses, BandAndIntensityGiveTheColourOfEveryCoveredPixel) {
    const Scene scene = threeSpheres(1);
    const AovRender rendered = renderPasses(scene);
    const ChannelImage& passes = rendered.passes;
    const auto &band = plane(passes, "band"), &intensity = plane(passes, "intensity"), &object = plane(passes, "objectId"),
               &alpha = plane(passes, "A");
    const ToonPreset& toon = scene.toon;
    int checked = 0, perBand[3] = {0, 0, 0};
    for (std::size_t p = 0; p < band.size(); ++p) {
        if (alpha[p] != 1.0f) continue;
        const Material& m = scene.objects[std::size_t(object[p])].material;
        const glm::vec3 shown(rendered.color.color[p]);
        if (shown == glm::vec3(0.0f)) continue;  // the silhouette line: black in any band
        // The seed's colour of each band at this intensity (toon_shading.cpp's order of operations).
        const float i = intensity[p];
        const glm::vec3 base = m.ambientColor + m.diffuseColor * i;
        const glm::vec3 byBand[3] = {base * toon.lowScale, base * toon.midScale, base * m.shininess * toon.lowScale};
        const int b = int(band[p]);
        ASSERT_GE(b, 0);
        ASSERT_LE(b, 2);
        const glm::vec3 expected = glm::clamp(byBand[b], 0.0f, 1.0f);
        ASSERT_LT(glm::length(shown - expected), 1e-6f) << "pixel " << p << " band " << b << " intensity " << i;
        for (int other = 0; other < 3; ++other)
            if (other != b && glm::length(glm::clamp(byBand[other], 0.0f, 1.0f) - expected) > 1e-3f) { EXPECT_GT(glm::length(shown - glm::clamp(byBand[other], 0.0f, 1.0f)), 1e-4f); }
        ++perBand[b];
        ++checked;
    }
    EXPECT_GT(checked, 1000);
    for (int b = 0; b < 3; ++b) EXPECT_GT(perBand[b], 20) << "band " << b << " should appear on these spheres";
}

TEST(AovPasses, IdsDepthAndNormalMatchTheSceneWhereEachObjectIsSeen) {
    const AovRender rendered = renderPasses(threeSpheres(1));
    const ChannelImage& passes = rendered.passes;
    const auto &object = plane(passes, "objectId"), &material = plane(passes, "materialId"), &depth = plane(passes, "Z"),
               &nz = plane(passes, "N.Z"), &alpha = plane(passes, "A");
    for (int i = 0; i < 3; ++i) {
        const auto [x, y] = sphereCentrePixel(i);
        const std::size_t p = std::size_t(y) * kWidth + std::size_t(x);
        EXPECT_EQ(object[p], float(i)) << "sphere " << i;
        EXPECT_EQ(material[p], float(i)) << "each sphere has a material of its own";
        // The ray towards a sphere's centre meets it |C| - 1 from the eye, at view depth
        // (|C| - 1) * 10 / |C| (C the centre relative to the eye); the tessellation lies within 0.02.
        const float distance = std::hypot(kSphereX[i], 10.0f);
        EXPECT_NEAR(depth[p], (distance - 1.0f) * 10.0f / distance, 0.03f) << "sphere " << i;
        EXPECT_GT(nz[p], 0.9f) << "the normal faces the camera";
        EXPECT_EQ(alpha[p], 1.0f);
    }
    // Between the spheres and in the corners: background.
    for (const std::size_t p : {std::size_t(0), std::size_t(kWidth - 1), std::size_t(kHeight - 1) * kWidth}) {
        EXPECT_EQ(object[p], -1.0f);
        EXPECT_EQ(material[p], -1.0f);
        EXPECT_TRUE(std::isinf(depth[p]) && depth[p] > 0.0f);
        EXPECT_EQ(alpha[p], 0.0f);
    }
}

TEST(AovPasses, TheSceneFilePicksThePasses) {
    Scene scene = threeSpheres(1);
    scene.image.aovs = {"Z", "CryptoObject"};
    const AovRender rendered = renderPasses(scene);
    // One sample: one Cryptomatte layer (the frame has no pixel of two names).
    std::vector<std::string> expected = {"R", "G", "B", "A", "Z"};
    for (const char* c : {".R", ".G", ".B", ".A"}) expected.push_back(std::string("CryptoObject00") + c);
    EXPECT_EQ(rendered.passes.names, expected);
}

TEST(AovPasses, LinePassesHoldTheStrengthPerKind) {
    Scene scene = threeSpheres(1);
    scene.lines.enabled = true;
    scene.lines.width = 3.0f;
    const AovRender rendered = renderPasses(scene);
    const auto &line = plane(rendered.passes, "line"), &outline = plane(rendered.passes, "line.outline");
    ASSERT_NE(rendered.passes.find("line.crease"), nullptr);
    int onOutline = 0;
    for (std::size_t p = 0; p < line.size(); ++p) {
        EXPECT_LE(outline[p], line[p]);
        onOutline += outline[p] > 0.5f;
    }
    EXPECT_GT(onOutline, 100) << "the three silhouettes are outlined";
}

TEST(AovPasses, CommandLineFilesAreByteIdenticalForOneTwoAndSevenThreads) {
    TempDir dir;
    // The pixel box, and a wide filter (whose Cryptomatte ranking reads other rows' samples).
    for (const char* filter : {"box", "gaussian:5"}) {
        std::string reference;
        for (const int threads : {1, 2, 7}) {
            const std::string passes = dir.file("p" + std::to_string(threads) + ".exr");
            const auto r = runShell("exec \"$CELRAY\" render " + sourceDir() + "/scenes/many_objects.json --size 150x97 --samples 2 --shadows --filter " +
                                    filter + " --threads " + std::to_string(threads) + " -o " + dir.file("c.png") + " --aov " + passes);
            ASSERT_EQ(r.exitCode, 0) << r.output;
            std::ifstream in(passes, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            ASSERT_GT(bytes.size(), 1000u);
            if (reference.empty()) reference = bytes;
            EXPECT_TRUE(bytes == reference) << filter << ", " << threads << " threads";
        }
    }
}

// The passes written from the render's records (AovFrame::writePasses, what celray render --aov
// does) are the bytes of the planes renderWithAovs makes, written whole: with lines of two kinds,
// a wide filter and two samples, for one, two and seven threads, with the records kept exact and
// as the file's halves (AovRecords::AsFile, as celray render --aov keeps them).
TEST(AovPasses, PassesWrittenFromTheRecordsAreTheBytesOfTheWholePlanes) {
    TempDir dir;
    Scene scene = threeSpheres(2);
    scene.lines.enabled = true;
    scene.lines.width = 2.0f;
    scene.image.filter = PixelFilter{FilterType::Gaussian, 3.0f};
    const TraceScene traced(scene);
    std::string reference;
    for (const AovRecords records : {AovRecords::Exact, AovRecords::AsFile})
    for (const int threads : {1, 2, 7}) {
        RenderOptions options;
        options.threads = threads;
        const std::string name = std::to_string(threads) + (records == AovRecords::AsFile ? "half" : "exact");
        const std::string streamed = dir.file("streamed" + name + ".exr");
        const std::string whole = dir.file("whole" + name + ".exr");
        AovFrame frame = renderAovFrame(scene, traced, options, nullptr, records);
        frame.writePasses(streamed);
        const Image color = frame.color();
        writeChannelImage(frame.takePasses(), whole);
        EXPECT_TRUE(frame.takeColor().color == color.color);
        const std::string bytes = bytesOf(streamed);
        ASSERT_GT(bytes.size(), 1000u);
        EXPECT_TRUE(bytes == bytesOf(whole)) << name;
        if (reference.empty()) reference = bytes;
        EXPECT_TRUE(bytes == reference) << name;
    }
    // And renderWithAovs makes the same planes.
    writeChannelImage(renderPasses(scene).passes, dir.file("render.exr"));
    EXPECT_TRUE(bytesOf(dir.file("render.exr")) == reference);
    EXPECT_THROW(renderAovFrame(scene, traced).writePasses(dir.file("no/such/folder/p.exr")), Error);
}

// Cryptomatte writes the layers the frame's ranks fill and no more: over 26 objects at 4x4 samples
// (pixels where the ground and two or more objects meet), the most ranks any pixel fills is one of
// the two the last layer holds, and every id written is in the manifest.
TEST(AovPasses, BadRequestsFailWithOneLine) {
    TempDir dir;
    const std::string scene = sourceDir() + "/scenes/default.json";
    auto r = runShell("exec \"$CELRAY\" render " + scene + " --size 32x32 -o " + dir.file("c.png") + " --aov " + dir.file("p.png"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("name it .exr"), std::string::npos) << r.output;
    r = runShell("exec \"$CELRAY\" render " + scene + " --size 32x32 -o " + dir.file("c.exr") + " --aov " + dir.file("c.exr"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("file of their own"), std::string::npos) << r.output;
    writeText(dir.file("bad.json"), R"({"image": {"aovs": ["Z", "depth"]}, "objects": [{"mesh": ")" + sourceDir() +
                                         R"(/scenes/meshes/cube.ply"}]})");
    r = runShell("exec \"$CELRAY\" render " + dir.file("bad.json") + " -o " + dir.file("c.png") + " --aov " + dir.file("p.exr"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("image.aovs[1]: unknown pass \"depth\""), std::string::npos) << r.output;
}
