// The general toon model in traced images whose answer geometry predicts: band edges, the
// softness width and the rim ring of a sphere lit along the view axis; the cel preset's highlight
// against its mid band; byte-identical images for any thread count.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/image_file.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_ramp.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 401;  // odd, so the middle row's pixel centres lie on the view axis
constexpr double kDistance = 5.0;
constexpr float kFovy = 30.0f;
const glm::vec3 kLow(0.1f, 0.2f, 0.3f), kMid(0.4f, 0.5f, 0.6f), kTop(0.9f, 0.8f, 0.7f);

double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((f(lo) < 0) == (f(mid) < 0)) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

// Pixel coordinate (from the left edge) of the unit sphere's point whose normal makes angle acos(c)
// with the view axis, in the x-z plane.
double pixelOfNormalCosine(double c) {
    const double x = std::sqrt(1.0 - c * c), depth = kDistance - c;
    return ((x / depth) / std::tan(glm::radians(double(kFovy)) / 2.0) + 1.0) / 2.0 * kSize;
}

// N.V at that point, V towards the eye.
double facingAtNormalCosine(double c) { return (kDistance * c - 1.0) / std::sqrt(1.0 + kDistance * kDistance - 2.0 * kDistance * c); }

ToonModelBand colorBand(float above, const glm::vec3& color) {
    ToonModelBand b;
    b.above = above;
    b.hasColor = true;
    b.color = color;
    return b;
}

// A directional light along the view axis with point lighting: intensity is the normal's view z.
Scene sphereOnAxis() {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 512, 256), kSize, kSize);
    scene.camera.eye = glm::vec3(0, 0, float(kDistance));
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = kFovy;
    scene.camera.near = 0.5f;
    scene.camera.far = 20.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0, 0, 1, 0));
    scene.toon.lighting = LightingMode::Point;
    scene.toon.silhouetteLine = false;
    ToonModel& m = scene.toon.model.emplace();
    m.bands = {colorBand(0.0f, kLow), colorBand(0.5f, kMid), colorBand(0.8f, kTop)};
    return scene;
}

glm::vec3 rgb(const Framebuffer& fb, int x) { return glm::vec3(fb.color[fb.index(x, kSize / 2)]); }

// First pixel walking right from the centre along the middle row whose colour satisfies the test.
int firstPixel(const Framebuffer& fb, const std::function<bool(const glm::vec3&)>& test, int from = kSize / 2) {
    for (int x = from; x < kSize; ++x)
        if (test(rgb(fb, x))) return x;
    return -1;
}

void expectEdgeAt(int firstOutside, double predicted, const char* what) {
    ASSERT_GE(firstOutside, 0) << what << ": no transition found";
    EXPECT_NEAR(firstOutside + 0.5, predicted, 1.0) << what << ": predicted edge at pixel " << predicted;
}

}  // namespace

TEST(ToonModelImages, FlatBandsChangeAtThePredictedRadii) {
    const Framebuffer fb = renderScene(sphereOnAxis());
    const int top = firstPixel(fb, [](const glm::vec3& c) { return c != kTop; });
    const int mid = firstPixel(fb, [](const glm::vec3& c) { return c != kTop && c != kMid; });
    expectEdgeAt(top, pixelOfNormalCosine(0.8), "top band edge (intensity 0.8)");
    expectEdgeAt(mid, pixelOfNormalCosine(0.5), "mid band edge (intensity 0.5)");
    // Flat: every pixel of a band is exactly its colour, up to the sphere's edge.
    for (int x = top; x < mid; ++x) EXPECT_EQ(rgb(fb, x), kMid) << x;
    const int edge = int(pixelOfNormalCosine(0.0)) - 1;
    for (int x = mid; x < edge; ++x) EXPECT_EQ(rgb(fb, x), kLow) << x;
}

TEST(ToonModelImages, SoftnessBlendsOverItsWidthInIntensity) {
    Scene scene = sphereOnAxis();
    scene.toon.model->softness = 0.1f;
    const Framebuffer fb = renderScene(scene);
    // Past the top edge's own blend (0.75 to 0.85), the mid band is flat until 0.55.
    const int flatMid = int(pixelOfNormalCosine(0.7));
    ASSERT_EQ(rgb(fb, flatMid), kMid);
    expectEdgeAt(firstPixel(fb, [](const glm::vec3& c) { return c != kMid; }, flatMid), pixelOfNormalCosine(0.55),
                 "blend start (0.5 + softness / 2)");
    expectEdgeAt(firstPixel(fb, [](const glm::vec3& c) { return c == kLow; }, flatMid), pixelOfNormalCosine(0.45),
                 "blend end (0.5 - softness / 2)");
}

TEST(ToonModelImages, RimRingStartsWhereNDotVMeetsItsThreshold) {
    Scene scene = sphereOnAxis();
    ToonRim& rim = scene.toon.model->rim;
    rim.enabled = true;
    rim.threshold = 0.3f;
    rim.color = glm::vec3(1.0f, 0.0f, 1.0f);
    const Framebuffer fb = renderScene(scene);
    const double c = bisect([](double x) { return facingAtNormalCosine(x) - 0.3; }, 0.2, 1.0);
    expectEdgeAt(firstPixel(fb, [&](const glm::vec3& v) { return v == rim.color; }) , pixelOfNormalCosine(c), "rim (N.V = 0.3)");
}

TEST(ToonModelImages, LightColourMultipliesTheLitBandsOnly) {
    Scene scene = sphereOnAxis();
    scene.keyLight().color = glm::vec3(1.0f, 0.5f, 0.25f);
    const Framebuffer fb = renderScene(scene);
    EXPECT_EQ(rgb(fb, kSize / 2), kTop * scene.keyLight().color);
    EXPECT_EQ(rgb(fb, int(pixelOfNormalCosine(0.35))), kLow);  // the silhouette is at 1 / kDistance
}

TEST(ToonModelImages, CelHighlightIsNeverDarkerThanItsMidBand) {
    Scene scene = sphereOnAxis();
    const glm::vec4 light = scene.keyLight().seedPosition();
    scene.toon = presetByName("cel");
    scene.keyLight().setSeedPosition(light);
    for (const float shininess : {0.5f, 1.0f, 32.0f}) {
        scene.objects[0].material.shininess = shininess;
        scene.objects[0].material.diffuseColor = glm::vec3(0.8f, 0.3f, 0.2f);
        const Framebuffer fb = renderScene(scene);
        const glm::vec3 highlight = rgb(fb, kSize / 2);
        const glm::vec3 mid = rgb(fb, int(pixelOfNormalCosine(0.6)));
        EXPECT_EQ(fb.records[fb.index(kSize / 2, kSize / 2)].band, ToonBand::Highlight);
        for (int k = 0; k < 3; ++k) EXPECT_GE(highlight[k], mid[k]) << "shininess " << shininess;
        EXPECT_NE(highlight, mid);
    }
}

TEST(ToonModelImages, GeneralPresetsAreByteIdenticalForAnyThreadCount) {
    SceneLoadOptions load;
    load.width = 150;
    load.height = 97;
    for (const char* preset : {"cel", "soft"}) {
        LoadedScene loaded = loadSceneFile(sourceDir() + "/scenes/many_objects.json", load);
        loaded.scene.toon = presetByName(preset);
        loaded.scene.shadows = true;
        loaded.scene.image.samples = 2;
        const TraceScene traced(loaded.scene);
        RenderOptions options;
        options.threads = 1;
        const ColorPlane reference = render(loaded.scene, traced, options).color;
        for (const int threads : {2, 7}) {
            options.threads = threads;
            const ColorPlane image = render(loaded.scene, traced, options).color;
            EXPECT_EQ(0, std::memcmp(image.data(), reference.data(), image.size() * sizeof(glm::vec4))) << preset << ", " << threads;
        }
    }
}

// A ramp is loaded data: read once (setToonRamp, or the scene loader) and held as texels, so a
// render reads no file: the image is the same after the file is gone. A model naming a ramp file
// whose texels were never read is refused naming the field, not read behind the host's back.
TEST(ToonModelImages, ARampIsReadOnceAndRendersWithoutItsFile) {
    TempDir dir;
    Image8 ramp;
    ramp.width = 4;
    ramp.height = 1;
    ramp.channels = 3;
    ramp.pixels = {30, 20, 60, 120, 90, 140, 220, 200, 180, 255, 250, 235};
    writeImage(ramp, dir.file("ramp.png"));
    Scene scene = sphereOnAxis();
    const Framebuffer bands = renderScene(scene);
    setToonRamp(*scene.toon.model, dir.file("ramp.png"));
    ASSERT_EQ(scene.toon.model->ramp.size(), 4u);
    EXPECT_TRUE(scene.toon.model->bands.empty());
    EXPECT_EQ(scene.toon.model->ramp[1], glm::vec3(120.0f, 90.0f, 140.0f) / 255.0f);
    const Framebuffer before = renderScene(scene);
    ASSERT_EQ(std::remove(dir.file("ramp.png").c_str()), 0);
    const Framebuffer after = renderScene(scene);
    EXPECT_TRUE(before.color == after.color);
    EXPECT_FALSE(before.color == bands.color);  // the ramp, not the bands, shades it

    // The scene loader reads it once too: a loaded scene renders after its ramp file is gone.
    writeImage(ramp, dir.file("ramp.png"));
    writeText(dir.file("s.json"), R"({"toon": {"lighting": "point", "ramp": "ramp.png"}, "objects": [{"mesh": ")" + sourceDir() +
                                      R"(/scenes/meshes/sphere.ply"}]})");
    SceneLoadOptions load;
    load.width = 64;
    load.height = 64;
    Scene loaded = loadSceneFile(dir.file("s.json"), load).scene;
    ASSERT_TRUE(loaded.toon.model.has_value());
    EXPECT_EQ(loaded.toon.model->ramp, scene.toon.model->ramp);
    ASSERT_EQ(std::remove(dir.file("ramp.png").c_str()), 0);
    EXPECT_NO_THROW(renderScene(loaded));

    scene.toon.model->ramp.clear();
    EXPECT_NE(errorOf([&] { renderScene(scene); }).find("toon.ramp: the ramp's texels are not read"), std::string::npos)
        << errorOf([&] { renderScene(scene); });
}
