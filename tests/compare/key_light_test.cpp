// The key light's intensity and spot cone (toon/shading/key_light.hpp) on both back ends: the band
// edges of a sphere move to where cos(theta) * intensity crosses the thresholds, a spot key's lit
// disc on a plane has the radii its angles predict, the raster version agrees with the tracer, and
// the spot-key scene with shadows is byte-identical for any thread count.
#include <cmath>
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/shading/fill_light.hpp"
#include "toon/shading/toon_shading.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"
#include <celray/compare.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 401;  // odd: the middle row's pixel centres lie on the view axis
constexpr float kRadius = 1.0f, kDistance = 5.0f, kFovy = 30.0f;

double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((f(lo) < 0) == (f(mid) < 0)) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

// The sphere of analytic_images_test, lit along the view axis: in the seed's lighting mode the
// view-space light (0, 0, 10) is the direction (0, 0, 1), so N.L is the normal's view-space z.
Scene sphereOnAxis(float intensity) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), kRadius, 512, 256), kSize, kSize);
    scene.camera.eye = glm::vec3(0, 0, kDistance);
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = kFovy;
    scene.camera.near = 0.5f;
    scene.camera.far = 20.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0, 0, kDistance + 10.0f, 1.0f));
    scene.keyLight().intensity = intensity;
    validateScene(scene);
    return scene;
}

// Horizontal pixel coordinate of the middle-row sphere point whose normal makes angle acos(c) with
// the view axis.
double pixelOfNormalCosine(double c) {
    const double s = std::sqrt(1.0 - c * c);
    const double x = kRadius * s, depth = kDistance - kRadius * c;
    return ((x / depth) / std::tan(glm::radians(double(kFovy)) / 2.0) + 1.0) / 2.0 * kSize;
}

// The band of each pixel, from either back end: the tracer's records, or the raster probe's
// intensity (what its fragment shader computed) put through the same thresholds.
struct Bands {
    int width = 0, height = 0;
    std::vector<int> band;  // -1: background
    int at(int x, int y) const { return band[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
};

Bands tracedBands(const Scene& scene) {
    const Framebuffer fb = renderScene(scene);
    Bands out{fb.width, fb.height, {}};
    for (const PixelRecord& r : fb.records) out.band.push_back(r.object == kNoHit ? -1 : int(r.band));
    return out;
}

Bands rasterBands(const Scene& scene) {
    RasterOptions options;
    options.probe = true;
    raster::RasterRenderer renderer(scene, options);
    const raster::RasterProbe probe = renderer.renderProbe();
    Bands out{probe.width, probe.height, {}};
    for (std::size_t i = 0; i < probe.intensity.size(); ++i)
        out.band.push_back(probe.object[i] == kNoHit ? -1 : int(bandOf(probe.intensity[i], scene.toon)));
    return out;
}

// First pixel, walking right from the centre along the middle row, in a band other than `inside`.
int firstPixelOutside(const Bands& b, ToonBand inside) {
    const int y = b.height / 2;
    for (int x = b.width / 2; x < b.width; ++x)
        if (b.at(x, y) != int(inside)) return x;
    return -1;
}

void expectEdgeAt(int firstOutside, double predicted, const std::string& what) {
    ASSERT_GE(firstOutside, 0) << what << ": no transition found";
    EXPECT_NEAR(firstOutside + 0.5, predicted, 1.0) << what << ": predicted edge at pixel " << predicted;
}

void expectBackEndsAgree(const Scene& scene, const std::string& what) {
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.999) << what;
    EXPECT_EQ(m.unexplained(), 0u) << what;
}

}  // namespace

TEST(KeyLight, IntensityMovesTheSpheresBandEdgesOnBothBackEnds) {
    const float b = ToonPreset{}.bandThreshold, h = ToonPreset{}.highlightThreshold;
    // Half the intensity: the mid band ends where cos(theta) * 0.5 = bandThreshold, and there is no
    // highlight (it would need cos(theta) > 1.94).
    const Scene dim = sphereOnAxis(0.5f);
    for (const auto& [name, bands] : {std::pair{"traced", tracedBands(dim)}, std::pair{"raster", rasterBands(dim)}}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(bands.at(kSize / 2, kSize / 2), int(ToonBand::Mid));
        expectEdgeAt(firstPixelOutside(bands, ToonBand::Mid), pixelOfNormalCosine(b / 0.5), "mid band edge at cos = 0.4");
    }
    expectBackEndsAgree(dim, "intensity 0.5");
    // 1.5 times: the highlight reaches out to cos(theta) = 0.97 / 1.5 (the seed light's is 0.97).
    const Scene bright = sphereOnAxis(1.5f);
    for (const auto& [name, bands] : {std::pair{"traced", tracedBands(bright)}, std::pair{"raster", rasterBands(bright)}}) {
        SCOPED_TRACE(name);
        expectEdgeAt(firstPixelOutside(bands, ToonBand::Highlight), pixelOfNormalCosine(h / 1.5), "highlight edge at cos = 0.647");
    }
    expectBackEndsAgree(bright, "intensity 1.5");
}

TEST(KeyLight, TheRasterVersionLeavesTheSeedsProgramOnlyForAScalingKey) {
    Scene scene = sphereOnAxis(1.0f);
    EXPECT_NE(raster::RasterRenderer(scene).setup().colorProgram.find("phong.frag"), std::string::npos);
    scene.keyLight().intensity = 0.8f;
    EXPECT_NE(raster::RasterRenderer(scene).setup().colorProgram.find("built-in toon.frag"), std::string::npos);
    scene.keyLight().intensity = 1.0f;
    scene.keyLight().type = LightType::Spot;
    scene.keyLight().direction = glm::vec3(0, 0, -1);
    scene.keyLight().innerAngle = 10.0f;
    scene.keyLight().outerAngle = 40.0f;
    EXPECT_NE(raster::RasterRenderer(scene).setup().colorProgram.find("built-in toon.frag"), std::string::npos);
}

namespace {

constexpr double kSpotHeight = 2.0;

// A plane seen from straight above; the key light is a spot kSpotHeight above its centre, shining
// straight down, in the point lighting mode (N.L = the cosine of the angle off the spot's axis).
Scene planeUnderSpot(float innerAngle, float outerAngle) {
    Scene scene = sceneWithMesh(makeGroundPlane(4.0f, 0.0f, 16), 321, 321);
    scene.camera.eye = glm::vec3(0, 10, 0);
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 0, -1);
    scene.camera.fovy = 30.0f;
    scene.camera.near = 1.0f;
    scene.camera.far = 30.0f;
    scene.toon.lighting = LightingMode::Point;
    scene.keyLight().setSeedPosition(glm::vec4(0, float(kSpotHeight), 0, 1));
    scene.keyLight().type = LightType::Spot;
    scene.keyLight().direction = glm::vec3(0, -1, 0);
    scene.keyLight().innerAngle = innerAngle;
    scene.keyLight().outerAngle = outerAngle;
    validateScene(scene);
    return scene;
}

// The plane point (x, z) each pixel's primary ray hits.
glm::dvec2 planePoint(const RayCamera& camera, int height, int x, int y) {
    const PrimaryRay ray = camera.ray(x + 0.5, (height - 1 - y) + 0.5);
    const double t = -double(ray.origin.y) / double(ray.direction.y);
    return {ray.origin.x + t * ray.direction.x, ray.origin.z + t * ray.direction.z};
}

// The band intensity at distance r from the spot's foot: cos(theta) * cone(cos(theta)).
double spotIntensity(double r, float innerAngle, float outerAngle) {
    const double c = kSpotHeight / std::sqrt(kSpotHeight * kSpotHeight + r * r);
    return c * glslSmoothstep(std::cos(glm::radians(outerAngle)), std::cos(glm::radians(innerAngle)), float(c));
}

// Every plane pixel well inside the predicted radii is in the band they predict: the highlight up
// to cos(theta) = highlightThreshold, the mid band out to where I falls to bandThreshold (in the
// cone's falloff), the lowest band beyond.
void expectDiscRadii(const Scene& scene, const Bands& bands, float innerAngle, float outerAngle, const std::string& what) {
    const RayCamera camera(scene.camera, scene.image.width, scene.image.height);
    const double pixel = 2.0 * 10.0 * std::tan(glm::radians(15.0)) / scene.image.width;  // world size of a pixel on the plane
    const double highlightRadius = kSpotHeight * std::tan(std::acos(double(scene.toon.highlightThreshold)));
    const double tanInner = std::tan(glm::radians(double(innerAngle))), tanOuter = std::tan(glm::radians(double(outerAngle)));
    const double litRadius = bisect([&](double r) { return spotIntensity(r, innerAngle, outerAngle) - scene.toon.bandThreshold; },
                                    kSpotHeight * tanInner, kSpotHeight * tanOuter);
    int counts[3] = {0, 0, 0};
    for (int y = 0; y < bands.height; ++y)
        for (int x = 0; x < bands.width; ++x) {
            if (bands.at(x, y) < 0) continue;
            const double r = glm::length(planePoint(camera, bands.height, x, y));
            int expected = -1;
            if (r < highlightRadius - 1.5 * pixel) expected = int(ToonBand::Highlight);
            else if (r > highlightRadius + 1.5 * pixel && r < litRadius - 1.5 * pixel) expected = int(ToonBand::Mid);
            else if (r > litRadius + 1.5 * pixel) expected = int(ToonBand::Low);
            if (expected < 0) continue;
            ++counts[expected];
            EXPECT_EQ(bands.at(x, y), expected) << what << ": pixel " << x << ", " << y << " at r = " << r << " (lit disc radius "
                                                << litRadius << ")";
        }
    EXPECT_GT(counts[0], 1000) << what;
    EXPECT_GT(counts[1], 1000) << what;
    EXPECT_GT(counts[2], 300) << what;
}

}  // namespace

TEST(KeyLight, ASpotKeysLitDiscFollowsItsAnglesOnBothBackEnds) {
    for (const auto& [inner, outer] : {std::pair{20.0f, 30.0f}, std::pair{25.0f, 45.0f}}) {
        const Scene scene = planeUnderSpot(inner, outer);
        const std::string what = "cone " + std::to_string(inner) + "/" + std::to_string(outer);
        expectDiscRadii(scene, tracedBands(scene), inner, outer, what + " traced");
        expectDiscRadii(scene, rasterBands(scene), inner, outer, what + " raster");
        expectBackEndsAgree(scene, what);
    }
}

TEST(KeyLight, TheSpotlightSceneIsByteIdenticalForAnyThreadCount) {
    SceneLoadOptions load;
    load.width = 320;
    load.height = 180;
    Scene scene = loadSceneFile(sourceDir() + "/scenes/spotlight.json", load).scene;
    ASSERT_EQ(scene.keyLight().type, LightType::Spot);
    ASSERT_TRUE(scene.shadows);
    scene.image.samples = 2;
    const Framebuffer one = renderScene(scene, true, 1);
    std::size_t shadowed = 0;
    for (const PixelRecord& r : one.records) shadowed += r.shadowed;
    EXPECT_GT(shadowed, 500u) << "the spot key's shadows";
    for (int threads : {2, 7}) {
        const Framebuffer many = renderScene(scene, true, threads);
        ASSERT_EQ(one.color.size(), many.color.size());
        EXPECT_EQ(0, std::memcmp(one.color.data(), many.color.data(), one.color.size() * sizeof(glm::vec4))) << threads << " threads";
    }
}
