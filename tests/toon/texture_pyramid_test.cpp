// The MIP pyramid the tracer samples: levels made by OpenGL's size rule and Mesa's filter, a
// checker sampled at known footprints gives the analytic box and trilinear values, anisotropic
// filtering keeps a grazing footprint sharp where trilinear blurs it, and the levels are the same
// bits for any thread count.
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "toon/image/texture_pyramid.hpp"

using namespace celray;

namespace {

// An 8-bit image of side x side texels, grey `value(x, y)` (y = 0 the bottom row).
template <class Value>
TextureImage greyImage(int width, int height, Value value) {
    TextureImage image;
    image.width = width;
    image.height = height;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint8_t g = value(x, y);
            for (const std::uint8_t channel : {g, g, g, std::uint8_t(255)}) image.bytes.push_back(channel);
        }
    return image;
}

// A checker of 2x2-texel squares, 0 and 255, on 16x16 texels: level 1 is the one-texel checker of
// the same squares, level 2 and coarser a uniform 128 (127.5 rounded, as OpenGL stores 8 bits).
TexturePyramid checker() {
    return TexturePyramid(greyImage(16, 16, [](int x, int y) { return std::uint8_t(((x / 2 + y / 2) % 2) ? 255 : 0); }));
}

// A footprint of `texels` texels of level 0 (16 of them a side) each way around uv.
TextureFootprint square(glm::vec2 uv, float texels) {
    TextureFootprint f;
    f.uv = uv;
    f.dx = glm::vec2(texels / 16.0f, 0.0f);
    f.dy = glm::vec2(0.0f, texels / 16.0f);
    return f;
}

float grey(const glm::vec3& c) {
    EXPECT_EQ(c.r, c.g);
    EXPECT_EQ(c.g, c.b);
    return c.r;
}

}  // namespace

TEST(TexturePyramid, LevelsHalveRoundingDownToOneTexel) {
    const TexturePyramid p(greyImage(5, 3, [](int, int) { return std::uint8_t(7); }));
    ASSERT_EQ(p.levels(), 3);
    EXPECT_EQ(p.width(1), 2);
    EXPECT_EQ(p.height(1), 1);
    EXPECT_EQ(p.width(2), 1);
    EXPECT_EQ(p.height(2), 1);
    EXPECT_EQ(checker().levels(), 5);  // 16, 8, 4, 2, 1
}

TEST(TexturePyramid, EachLevelIsTheBoxAverageOfTheOneAbove) {
    const TexturePyramid p = checker();
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_EQ(grey(p.texel(1, x, y)), ((x + y) % 2) ? 1.0f : 0.0f) << x << ", " << y;
    for (int level = 2; level < p.levels(); ++level) EXPECT_EQ(grey(p.texel(level, 0, 0)), 128.0f / 255.0f) << level;
    // An odd size: each texel the bilinear value at its centre in the level above (Mesa's blit).
    // Columns 0..4 of 0, 50, 100, 150, 200: level 1 has 2 texels at 1.25 - 0.5 = 0.75 and 3.75 - 0.5 = 3.25.
    const TexturePyramid odd(greyImage(5, 1, [](int x, int) { return std::uint8_t(50 * x); }));
    EXPECT_EQ(grey(odd.texel(1, 0, 0)), 38.0f / 255.0f);   // 37.5 rounded up
    EXPECT_EQ(grey(odd.texel(1, 1, 0)), 163.0f / 255.0f);  // 162.5 rounded up
}

TEST(TexturePyramid, ACheckerAtKnownFootprintsGivesTheAnalyticValues) {
    const TexturePyramid p = checker();
    const TextureLookup lookup;  // trilinear, repeat
    const float eps = 1e-6f;
    // One texel of footprint at a texel's centre: that texel (level 0, no blend).
    EXPECT_NEAR(grey(p.sample(square({2.5f / 16, 0.5f / 16}, 1.0f), lookup)), 1.0f, eps);
    EXPECT_NEAR(grey(p.sample(square({0.5f / 16, 0.5f / 16}, 1.0f), lookup)), 0.0f, eps);
    // Half way between a black and a white texel centre: bilinear, one half.
    EXPECT_NEAR(grey(p.sample(square({2.0f / 16, 0.5f / 16}, 0.5f), lookup)), 0.5f, eps);
    // A quarter of the way: 0.25 white.
    EXPECT_NEAR(grey(p.sample(square({1.75f / 16, 0.5f / 16}, 0.5f), lookup)), 0.25f, eps);
    // Two texels: level 1 alone, the 2x2 box over a square: exactly its colour.
    EXPECT_NEAR(grey(p.sample(square({3.0f / 16, 1.0f / 16}, 2.0f), lookup)), 1.0f, eps);
    // 2^1.5 texels: half level 1 (white here), half level 2 (128/255).
    EXPECT_NEAR(grey(p.sample(square({3.0f / 16, 1.0f / 16}, 2.8284271f), lookup)), 0.5f * 1.0f + 0.5f * 128.0f / 255.0f, 1e-5f);
    // Four texels and more: the box over 2x2 squares, a uniform grey, anywhere.
    for (const float texels : {4.0f, 9.0f, 64.0f})
        EXPECT_NEAR(grey(p.sample(square({0.37f, 0.81f}, texels), lookup)), 128.0f / 255.0f, eps) << texels;
    // The longer side decides: 4 texels one way and 1 the other is level 2, grey.
    TextureFootprint thin = square({3.0f / 16, 1.0f / 16}, 1.0f);
    thin.dx *= 4.0f;
    EXPECT_NEAR(grey(p.sample(thin, lookup)), 128.0f / 255.0f, eps);
}

TEST(TexturePyramid, AnisotropicFilteringKeepsAGrazingFootprintSharp) {
    // Rows alternate 0 and 255: constant along u, one-texel stripes along v.
    const TexturePyramid p(greyImage(16, 16, [](int, int y) { return std::uint8_t(y % 2 ? 255 : 0); }));
    TextureFootprint f;
    f.uv = glm::vec2(0.5f, 1.5f / 16);  // the centre of a white row
    f.dx = glm::vec2(8.0f / 16, 0.0f);  // 8 texels along u
    f.dy = glm::vec2(0.0f, 1.0f / 16);  // 1 along v
    TextureLookup trilinear, anisotropic;
    anisotropic.filter = TextureFilter::Anisotropic;
    anisotropic.maxAnisotropy = 16;
    // Trilinear takes level 3 (8 texels): the stripes averaged away.
    EXPECT_NEAR(grey(p.sample(f, trilinear)), 128.0f / 255.0f, 1e-6f);
    // Anisotropic: 8 samples of level 0 along the row: the row's white, exactly.
    EXPECT_NEAR(grey(p.sample(f, anisotropic)), 1.0f, 1e-6f);
    // At most 2 samples: each covers 4 texels, level 2, grey again.
    anisotropic.maxAnisotropy = 2;
    EXPECT_NEAR(grey(p.sample(f, anisotropic)), 128.0f / 255.0f, 1e-6f);
    // A round footprint is the same either way.
    anisotropic.maxAnisotropy = 16;
    const TextureFootprint round = square({0.3f, 0.6f}, 3.0f);
    EXPECT_EQ(p.sample(round, anisotropic), p.sample(round, trilinear));
}

TEST(TexturePyramid, WrapModesFollowOpenGL) {
    // Columns 0, 1, 2, 3 of 0, 80, 160, 240; one row.
    const TexturePyramid p(greyImage(4, 1, [](int x, int) { return std::uint8_t(80 * x); }));
    const float eps = 1e-6f;
    const TextureFootprint at = square({0.0f, 0.5f}, 0.1f);
    auto lookupAt = [&](float u, TextureWrap wrap) {
        TextureFootprint f = at;
        f.uv.x = u;
        TextureLookup l;
        l.wrapS = l.wrapT = wrap;
        return grey(p.sample(f, l)) * 255.0f;
    };
    EXPECT_NEAR(lookupAt(0.0f, TextureWrap::Repeat), 120.0f, eps * 255);   // between texel 3 and texel 0
    EXPECT_NEAR(lookupAt(0.0f, TextureWrap::Clamp), 0.0f, eps * 255);      // the edge texel
    EXPECT_NEAR(lookupAt(0.0f, TextureWrap::Mirror), 0.0f, eps * 255);     // texel 0 and its mirror image
    EXPECT_NEAR(lookupAt(1.125f, TextureWrap::Mirror), 240.0f, eps * 255); // mirrored: texel 3
    EXPECT_NEAR(lookupAt(-0.875f, TextureWrap::Repeat), 0.0f, eps * 255);  // texel 0 one period left
    // Coordinates far outside the image (and NaN) stay within the image's colours (no overflow).
    for (const float u : {1e12f, -3e30f, std::numeric_limits<float>::quiet_NaN()})
        for (const TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror}) {
            const float value = lookupAt(u, wrap);
            EXPECT_TRUE(value >= 0.0f && value <= 240.001f) << u << " " << int(wrap) << ": " << value;
        }
}

TEST(TexturePyramid, LevelsAreTheSameBitsForAnyThreadCount) {
    auto image = [] {
        std::uint32_t state = 12345u;
        return greyImage(1001, 517, [&](int, int) {
            state = state * 1664525u + 1013904223u;
            return std::uint8_t(state >> 24);
        });
    };
    auto build = [&](int threads) {
        tbb::task_arena arena(threads);
        std::vector<glm::vec3> texels;
        arena.execute([&] {
            const TexturePyramid p(image());
            for (int level = 1; level < p.levels(); ++level)
                for (int y = 0; y < p.height(level); ++y)
                    for (int x = 0; x < p.width(level); ++x) texels.push_back(p.texel(level, x, y));
        });
        return texels;
    };
    const std::vector<glm::vec3> one = build(1);
    EXPECT_EQ(one.size(), 500u * 258 + 250 * 129 + 125 * 64 + 62 * 32 + 31 * 16 + 15 * 8 + 7 * 4 + 3 * 2 + 1 * 1);
    EXPECT_EQ(one, build(2));
}
