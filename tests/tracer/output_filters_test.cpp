// Coverage alpha and the reconstruction filters of the tracer (image.alpha, image.filter): alpha 1
// inside a sphere, 0 on the background, fractional only on its edge; filter weights normalised (a
// flat frame stays flat); a Gaussian's edge wider than the box's; the same bytes for any thread count.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 97;

Scene sphere(int samples) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 128, 64), kSize, kSize);
    scene.camera.eye = glm::vec3(0, 0, 5);
    scene.camera.target = glm::vec3(0);
    scene.camera.fovy = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(2, 3, 10, 1));
    scene.image.background = glm::vec3(0.2f, 0.4f, 0.6f);
    scene.image.samples = samples;
    return scene;
}

// The distance from the image centre (in pixels) of the sphere's silhouette.
double silhouetteRadius() {
    const double d = 5.0, r = 1.0;
    const double tanAngle = r / std::sqrt(d * d - r * r);
    return tanAngle / std::tan(glm::radians(15.0)) * kSize / 2.0;
}

double distanceFromCentre(int x, int y) { return std::hypot(x + 0.5 - kSize / 2.0, y + 0.5 - kSize / 2.0); }

// How many pixels of the middle row, right of the centre, are strictly between the sphere's colour
// at its rim and the background: the width of the anti-aliased edge.
int edgeWidth(const Framebuffer& fb) {
    int count = 0;
    for (int x = kSize / 2; x < kSize; ++x) {
        const float a = fb.at(x, kSize / 2).a;
        if (a > 0.0f && a < 1.0f) ++count;
    }
    return count;
}

bool sameBytes(const Framebuffer& a, const Framebuffer& b) {
    return a.color.size() == b.color.size() && std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0;
}

}  // namespace

TEST(CoverageAlpha, OneInsideZeroOutsideFractionalOnlyOnTheEdge) {
    Scene scene = sphere(4);
    scene.image.alpha = true;
    const Framebuffer fb = renderScene(scene);
    const double radius = silhouetteRadius();
    int fractional = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec4 c = fb.at(x, y);
            const double d = distanceFromCentre(x, y);
            // A pixel whose square lies wholly inside (outside) the silhouette (the polygon is
            // within half a pixel of the circle at this size) is covered by every (no) sample.
            if (d < radius - 1.5) {
                ASSERT_EQ(c.a, 1.0f) << x << "," << y;
            }
            if (d > radius + 1.5) {
                ASSERT_EQ(c.a, 0.0f) << x << "," << y;
                // Transparent background: nothing of image.background is composited in.
                ASSERT_EQ(glm::vec3(c), glm::vec3(0.0f)) << x << "," << y;
            }
            if (c.a > 0.0f && c.a < 1.0f) {
                ++fractional;
                EXPECT_NEAR(d, radius, 1.5) << x << "," << y;
                // Coverage with 16 samples: a multiple of 1/16.
                EXPECT_EQ(c.a * 16.0f, std::round(c.a * 16.0f)) << x << "," << y;
            }
        }
    EXPECT_GT(fractional, int(4.0 * radius));  // the whole ring (about 5.6 r pixels here), not a few pixels
}

TEST(CoverageAlpha, WithoutItTheBackgroundIsCompositedAsBefore) {
    const Framebuffer fb = renderScene(sphere(2));
    EXPECT_EQ(glm::vec3(fb.at(0, 0)), glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(fb.at(0, 0).a, 0.0f);
    EXPECT_EQ(fb.at(kSize / 2, kSize / 2).a, 1.0f);
}

TEST(ReconstructionFilter, APixelBoxIsTheSeedsAccumulatorBitForBit) {
    Scene scene = sphere(3);
    const Framebuffer seed = renderScene(scene);
    scene.image.filter = PixelFilter{FilterType::Box, 1.0f};
    EXPECT_TRUE(sameBytes(renderScene(scene), seed));
    // A box as wide as a pixel through the filter pass (a hair wider: the general path) is the same
    // mean up to rounding.
    scene.image.filter.width = 1.0001f;
    const Framebuffer general = renderScene(scene);
    for (std::size_t i = 0; i < seed.color.size(); ++i)
        for (int c = 0; c < 4; ++c) ASSERT_NEAR(general.color[i][c], seed.color[i][c], 2e-6f) << i;
}

TEST(ReconstructionFilter, AFlatFrameStaysFlat) {
    for (FilterType type : {FilterType::Box, FilterType::Gaussian, FilterType::BlackmanHarris}) {
        Scene scene = sphere(4);
        scene.camera.target = glm::vec3(0, 0, 10);  // looking away: background only
        scene.image.filter = PixelFilter{type, 4.5f};
        const Framebuffer fb = renderScene(scene);
        for (const glm::vec4& c : fb.color) {
            ASSERT_NEAR(c.r, 0.2f, 1e-6f) << filterTypeName(type);
            ASSERT_NEAR(c.g, 0.4f, 1e-6f) << filterTypeName(type);
            ASSERT_NEAR(c.b, 0.6f, 1e-6f) << filterTypeName(type);
            ASSERT_EQ(c.a, 0.0f) << filterTypeName(type);
        }
    }
}

TEST(ReconstructionFilter, WiderFiltersWidenTheEdgeProfile) {
    Scene scene = sphere(4);
    scene.image.alpha = true;
    const int box = edgeWidth(renderScene(scene));
    scene.image.filter = PixelFilter{FilterType::Gaussian, 3.0f};
    const int gaussian = edgeWidth(renderScene(scene));
    scene.image.filter = PixelFilter{FilterType::BlackmanHarris, 5.0f};
    const int blackmanHarris = edgeWidth(renderScene(scene));
    EXPECT_LE(box, 2);
    // Support 3 px: an edge reaches the pixels within 1.5 px of it on either side.
    EXPECT_GE(gaussian, box + 1);
    EXPECT_LE(gaussian, 4);
    EXPECT_GT(blackmanHarris, gaussian);
}

TEST(ReconstructionFilter, SameBytesForAnyThreadCount) {
    for (FilterType type : {FilterType::Gaussian, FilterType::BlackmanHarris}) {
        Scene scene = sphere(3);
        scene.image.width = 131;  // not a multiple of the tile size
        scene.image.alpha = type == FilterType::Gaussian;
        scene.image.filter = PixelFilter{type, 2.5f};
        const Framebuffer one = renderScene(scene, true, 1);
        for (int threads : {2, 7}) EXPECT_TRUE(sameBytes(renderScene(scene, true, threads), one)) << threads << " threads";
    }
}

TEST(ReconstructionFilter, TapsAreNonNegativeAndCoverTheWidth) {
    for (FilterType type : {FilterType::Box, FilterType::Gaussian, FilterType::BlackmanHarris})
        for (int samples : {1, 2, 4, 5}) {
            const PixelFilter filter{type, 3.0f};
            const FilterTaps taps = filterTaps(filter, samples);
            ASSERT_FALSE(taps.weights.empty());
            for (float w : taps.weights) EXPECT_GE(w, 0.0f);
            // Samples within 1.5 px of the centre: from the first sample of the pixel one left
            // (or the nearest beyond it) to the last of the pixel one right.
            EXPECT_GE(-taps.first, samples) << filterTypeName(type) << " " << samples;
            EXPECT_LE(-taps.first, 2 * samples) << filterTypeName(type) << " " << samples;
            // Symmetric about the pixel centre.
            const std::size_t n = taps.weights.size();
            for (std::size_t i = 0; i < n; ++i) EXPECT_FLOAT_EQ(taps.weights[i], taps.weights[n - 1 - i]);
        }
}
