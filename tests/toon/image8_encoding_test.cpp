// The one-pass 8-bit encoder of an encoded write (toon/image/image8_encoding): its sRGB byte is
// quantizeUnorm8(srgbEncode(x)) exactly, at every step of the curve and across the float range, and
// a whole image comes out as the float copy plus quantisation it replaces would make it, with and
// without alpha, for any thread count.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <celray/image.hpp>
#include <celray/image_file.hpp>
#include "toon/image/image8_encoding.hpp"
#include "toon/shading/toon_shading.hpp"

using namespace celray;

namespace {

std::uint8_t reference(float linear) { return quantizeUnorm8(srgbEncode(linear)); }

float ofBits(std::uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

// What writeImage did before the encoder: a float image of encoded straight colour, then toImage8.
Image8 referenceImage(const Image& image, const ImageEncoding& encoding) {
    Image out(image.width, image.height);
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const glm::vec4 c = image.color[i];
        glm::vec3 rgb(c);
        if (encoding.alpha) rgb = c.a > 0.0f ? rgb / c.a : glm::vec3(0.0f);
        if (encoding.colorSpace == ColorSpace::Srgb) rgb = glm::vec3(srgbEncode(rgb.r), srgbEncode(rgb.g), srgbEncode(rgb.b));
        out.color[i] = glm::vec4(rgb, c.a);
    }
    return toImage8(out, encoding.alpha ? 4 : 3);
}

}  // namespace

TEST(Image8Encoding, SrgbByteIsTheCurveQuantisedEverywhere) {
    // Every 1021st float from 0 to just above 1 (about a million values, each step of the curve
    // crossed many times), then the neighbourhood of each step where the byte changes.
    int checked = 0;
    for (std::uint32_t bits = 0; bits <= 0x3f810000u; bits += 1021u, ++checked)
        ASSERT_EQ(srgbByte(ofBits(bits)), reference(ofBits(bits))) << "at " << ofBits(bits);
    for (std::uint32_t bits = 0; bits <= 0x3f800000u;) {
        // Jump to just before the next byte change by bisection, then walk its ulps.
        const std::uint8_t at = reference(ofBits(bits));
        if (at == 255) break;
        std::uint32_t low = bits, high = 0x3f800000u;
        while (high - low > 1) {
            const std::uint32_t mid = low + (high - low) / 2;
            (reference(ofBits(mid)) > at ? high : low) = mid;
        }
        for (std::uint32_t b = low - std::min(low, 3u); b <= high + 3u; ++b, ++checked)
            ASSERT_EQ(srgbByte(ofBits(b)), reference(ofBits(b))) << "at " << ofBits(b);
        bits = high;
    }
    EXPECT_GT(checked, 1000000);
    for (float special : {-0.0f, -1.0f, -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(), 1.5f,
                          std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()})
        EXPECT_EQ(srgbByte(special), reference(special)) << special;
    EXPECT_EQ(srgbByte(0.5f), 188);
}

TEST(Image8Encoding, ImagesMatchTheFloatCopyForEveryEncodingAndThreadCount) {
    Image image(97, 61);  // not a multiple of any block
    std::mt19937 random(7);
    std::uniform_real_distribution<float> value(-0.2f, 1.3f), alpha(0.0f, 1.0f);
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const float a = i % 5 == 0 ? 0.0f : i % 7 == 0 ? 1.0f : alpha(random);
        image.color[i] = glm::vec4(value(random) * a, value(random) * a, value(random), a);
    }
    image.color[3] = glm::vec4(std::nanf(""), 0.5f, 2.0f, 0.5f);
    for (bool withAlpha : {false, true}) {
        for (ColorSpace space : {ColorSpace::Raw, ColorSpace::Srgb}) {
            ImageEncoding encoding;
            encoding.alpha = withAlpha;
            encoding.colorSpace = space;
            const Image8 expected = referenceImage(image, encoding);
            for (int threads : {1, 2, 7}) {
                tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
                const Image8 got = encodeImage8(image, encoding);
                ASSERT_EQ(got.channels, expected.channels);
                EXPECT_EQ(got.pixels, expected.pixels) << "alpha " << withAlpha << ", srgb " << (space == ColorSpace::Srgb) << ", "
                                                       << threads << " threads";
            }
        }
    }
}
