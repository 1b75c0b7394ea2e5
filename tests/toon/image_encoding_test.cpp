// Writing a render through an ImageEncoding (image.alpha, image.colorSpace): the sRGB curve at
// known values, straight alpha in PNG and premultiplied in EXR (read back from both files), the
// EXR's linear values and their tag agreeing with what the PNG shows, and the default encoding
// writing the seed's bytes.
#include <cmath>
#include <fstream>
#include <iterator>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::vector<float> readFloats(const std::string& path, OIIO::ImageSpec* spec = nullptr) {
    auto in = OIIO::ImageInput::open(path);
    EXPECT_TRUE(in) << path;
    if (!in) return {};
    if (spec) *spec = in->spec();
    std::vector<float> pixels(std::size_t(in->spec().width) * std::size_t(in->spec().height) * std::size_t(in->spec().nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
    return pixels;
}

std::vector<char> bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One row: opaque, half covered, a quarter covered, uncovered; premultiplied colour, as a render
// with alpha makes it (straight colour (0.5, 0.25, 1) under each alpha).
Image coveredRow() {
    Image image(4, 1);
    const float alphas[4] = {1.0f, 0.5f, 0.25f, 0.0f};
    for (int x = 0; x < 4; ++x) image.at(x, 0) = glm::vec4(glm::vec3(0.5f, 0.25f, 1.0f) * alphas[x], alphas[x]);
    return image;
}

}  // namespace

TEST(ImageEncoding, SrgbCurveAtKnownValues) {
    const auto eight = [](float linear) { return int(quantizeUnorm8(srgbEncode(linear))); };
    EXPECT_EQ(eight(0.0f), 0);
    EXPECT_EQ(eight(1.0f), 255);
    EXPECT_EQ(eight(0.5f), 188);
    EXPECT_EQ(eight(0.18f), 118);  // photographic middle grey
    EXPECT_EQ(eight(0.25f), 137);
    EXPECT_EQ(eight(0.0031308f), 10);  // the end of the linear toe: 12.92 * 0.0031308 * 255 = 10.3
    EXPECT_NEAR(srgbEncode(0.001f), 0.01292f, 1e-7f);
    // The round trip, beyond [0, 1] too (odd symmetry, the same power law).
    for (float v : {-2.0f, -0.3f, 0.0f, 0.002f, 0.04f, 0.5f, 1.0f, 3.5f}) EXPECT_NEAR(srgbDecode(srgbEncode(v)), v, 1e-6f * std::max(1.0f, std::abs(v)));
    EXPECT_NEAR(srgbDecode(188.0f / 255.0f), 0.5029f, 1e-4f);
}

TEST(ImageEncoding, PngGetsStraightAlphaExrPremultiplied) {
    TempDir dir;
    const Image image = coveredRow();
    ImageEncoding encoding;
    encoding.alpha = true;
    encoding.colorSpace = ColorSpace::Srgb;  // linear values: the EXR holds them as computed
    writeImage(image, dir.file("a.png"), encoding);
    writeImage(image, dir.file("a.exr"), encoding);
    const Image8 png = readImage8(dir.file("a.png"));
    ASSERT_EQ(png.channels, 4);
    const int straight[3] = {quantizeUnorm8(srgbEncode(0.5f)), quantizeUnorm8(srgbEncode(0.25f)), 255};
    const int alpha8[4] = {255, 128, 64, 0};
    for (int x = 0; x < 3; ++x) {
        for (int c = 0; c < 3; ++c) EXPECT_EQ(png.at(x, 0)[c], straight[c]) << x << " " << c;  // the same colour whatever the alpha
        EXPECT_EQ(png.at(x, 0)[3], alpha8[x]) << x;
    }
    for (int c = 0; c < 4; ++c) EXPECT_EQ(png.at(3, 0)[c], 0) << c;
    OIIO::ImageSpec spec;
    const std::vector<float> exr = readFloats(dir.file("a.exr"), &spec);
    ASSERT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.alpha_channel, 3);
    for (int x = 0; x < 4; ++x)
        for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(exr[std::size_t(x) * 4 + std::size_t(c)], image.at(x, 0)[c]) << x << " " << c;
}

TEST(ImageEncoding, RawExrHoldsTheLightThePngShowsAndIsTaggedLinear) {
    TempDir dir;
    const Image image = coveredRow();
    for (bool alpha : {false, true}) {
        ImageEncoding encoding;
        encoding.alpha = alpha;
        writeImage(image, dir.file("r.png"), encoding);
        writeImage(image, dir.file("r.exr"), encoding);
        const Image8 png = readImage8(dir.file("r.png"));
        OIIO::ImageSpec spec;
        const std::vector<float> exr = readFloats(dir.file("r.exr"), &spec);
        EXPECT_EQ(spec.get_string_attribute("oiio:ColorSpace"), "Linear");
        const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities");
        ASSERT_TRUE(chroma);
        ASSERT_EQ(chroma->nvalues() * int(chroma->type().arraylen), 8);
        const float* xy = static_cast<const float*>(chroma->data());
        EXPECT_FLOAT_EQ(xy[0], 0.64f);
        EXPECT_FLOAT_EQ(xy[7], 0.3290f);
        for (int x = 0; x < 4; ++x) {
            const float a = exr[std::size_t(x) * 4 + 3];
            EXPECT_EQ(a, image.at(x, 0).a);
            if (alpha && a == 0.0f) continue;
            for (int c = 0; c < 3; ++c) {
                // What a colour-managed viewer shows of the EXR: its straight linear value, sRGB-encoded.
                const float linear = exr[std::size_t(x) * 4 + std::size_t(c)] / (alpha ? a : 1.0f);
                EXPECT_EQ(int(quantizeUnorm8(srgbEncode(linear))), int(png.at(x, 0)[c])) << alpha << " " << x << " " << c;
            }
        }
    }
}

TEST(ImageEncoding, TheDefaultEncodingWritesTheSeedsBytes) {
    TempDir dir;
    Image image(5, 2);
    for (std::size_t i = 0; i < image.color.size(); ++i) image.color[i] = glm::vec4(0.1f * float(i), 0.3f, 1.2f, 1.0f);
    writeImage(image, dir.file("plain.png"));
    writeImage(image, dir.file("encoded.png"), ImageEncoding{});
    EXPECT_EQ(bytesOf(dir.file("plain.png")), bytesOf(dir.file("encoded.png")));
    EXPECT_EQ(readImage8(dir.file("encoded.png")).channels, 3);
}
