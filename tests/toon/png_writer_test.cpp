// PNG through libspng, without OpenImageIO: the pixels are stored as given (for RGB and grey, what
// OpenImageIO's PNG writer stored before, read back by OpenImageIO), the vectorised 8-bit conversion
// gives the scalar reference's bytes, and only a format other than PNG loads the image module.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/image/image_library.hpp"
#include "toon/image/png_bytes.hpp"
#include <celray/error.hpp>
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A render-like image: flat bands, a gradient, values beyond [0, 1], NaN and infinities.
Image testImage(int width, int height) {
    Image fb(width, height);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> any(-0.25f, 1.25f);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec4& c = fb.color[fb.index(x, y)];
            if (y < height / 3) c = glm::vec4(0.3f, 0.7f * (x > width / 2), 0.21f, 1.0f);
            else if (y < 2 * height / 3) c = glm::vec4(x / float(width - 1), y / float(height - 1), 0.5f, x % 3 / 2.0f);
            else c = glm::vec4(any(random), any(random), any(random), any(random));
        }
    fb.color[0] = glm::vec4(std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(), -0.0f);
    return fb;
}

// The bytes as stored: OpenImageIO would otherwise premultiply a PNG's alpha on reading.
Image8 readWithOpenImageIO(const std::string& path) {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << path;
    Image8 image;
    if (!in) return image;
    image.width = in->spec().width;
    image.height = in->spec().height;
    image.channels = in->spec().nchannels;
    image.pixels.resize(std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels));
    EXPECT_TRUE(in->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::UINT8, image.pixels.data()));
    return image;
}

// What the writer before libspng did: OpenImageIO's PNG writer, default settings.
void writeWithOpenImageIO(const Image8& image, const std::string& path) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    if (image.channels == 4) spec.alpha_channel = 3;
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()));
    ASSERT_TRUE(out->close());
}

}  // namespace

TEST(PngWriter, StoresThePixelsGivenAndWhatOpenImageIOStoredForRgb) {
    TempDir dir;
    const Image fb = testImage(67, 45);
    for (int channels = 1; channels <= 4; ++channels) {
        const Image8 image = toImage8(fb, channels);
        const std::string ours = dir.file("ours" + std::to_string(channels) + ".png");
        const std::string theirs = dir.file("oiio" + std::to_string(channels) + ".png");
        writeImage(image, ours);
        writeWithOpenImageIO(image, theirs);
        const Image8 a = readWithOpenImageIO(ours), b = readWithOpenImageIO(theirs);
        EXPECT_EQ(a.channels, channels);
        EXPECT_EQ(a.width, 67);
        EXPECT_EQ(a.height, 45);
        EXPECT_TRUE(a.pixels == image.pixels) << channels << " channels: not the pixels written";
        // celray's own reader (libspng) reads the bytes as stored.
        const Image8 back = readImage8(ours);
        EXPECT_EQ(back.channels, channels);
        EXPECT_TRUE(back.pixels == image.pixels) << channels;
        // Without alpha (every image celray itself writes is RGB) the files hold what OpenImageIO's
        // writer stored. With alpha they differ on purpose: OpenImageIO's writer took the values as
        // premultiplied and divided them by alpha; now they are stored as given, as the 8-bit
        // framebuffer holds them.
        if (channels == 1 || channels == 3) EXPECT_TRUE(a.pixels == b.pixels) << channels << " channels: not what OpenImageIO's writer stores";
        else EXPECT_FALSE(a.pixels == b.pixels) << channels << " channels: the test image has partial alpha";
    }
}

TEST(PngWriter, WritingAndReadingPngLoadsNoImageModule) {
    TempDir dir;
    writeImage(testImage(16, 9), dir.file("a.png"));
    checkWritableImagePath(dir.file("b.png"));
    EXPECT_EQ(readImage8(dir.file("a.png")).width, 16);
    EXPECT_FALSE(imageLibraryLoaded());
    // A float format loads it, on demand, and says from where.
    writeImage(testImage(16, 9), dir.file("a.exr"));
    EXPECT_TRUE(imageLibraryLoaded());
    EXPECT_NE(imageLibraryPath().find("libcelray_oiio.so"), std::string::npos) << imageLibraryPath();
    EXPECT_EQ(readImage8(dir.file("a.exr")).width, 16);
}

TEST(PngWriter, EncodeDecodeRoundTripInMemory) {
    const Image8 image = toImage8(testImage(31, 17), 4);
    const std::vector<std::uint8_t> bytes = encodePng(image);
    ASSERT_GT(bytes.size(), 8u);
    EXPECT_EQ(std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8), 0);
    std::string reason;
    const Image8 back = decodePng(bytes, reason);
    EXPECT_EQ(reason, "");
    EXPECT_EQ(back.width, 31);
    EXPECT_EQ(back.height, 17);
    EXPECT_EQ(back.channels, 4);
    EXPECT_TRUE(back.pixels == image.pixels);
    // Not a PNG: a reason, no pixels.
    const Image8 bad = decodePng(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 20), reason);
    EXPECT_NE(reason, "");
    EXPECT_TRUE(bad.pixels.empty());
    EXPECT_THROW(encodePng(Image8{}), Error);
}

TEST(PngWriter, VectorisedEightBitConversionGivesTheScalarBytes) {
    // Every tie k + 0.5 of the scaled value and its float neighbours, the ends of the range, the
    // specials, and a million random values in and around [0, 1].
    std::vector<float> values = {0.0f, -0.0f, 1.0f, 2.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(),
                                 std::nextafter(1.0f, 0.0f), std::nextafter(0.0f, 1.0f)};
    for (int k = 0; k < 256; ++k) {
        float tie = (float(k) + 0.5f) / 255.0f;
        for (int step = 0; step < 8; ++step) tie = std::nextafter(tie, 0.0f);
        for (int step = 0; step < 16; ++step, tie = std::nextafter(tie, 2.0f)) values.push_back(tie);
        values.push_back(float(k) / 255.0f);
    }
    std::mt19937 random(11);
    std::uniform_real_distribution<float> any(-0.1f, 1.1f);
    while (values.size() % 4 != 0 || values.size() < 1000000) values.push_back(any(random));
    Image image(int(values.size() / 4), 1);
    std::memcpy(image.color.data(), values.data(), values.size() * sizeof(float));
    for (int channels = 1; channels <= 4; ++channels) {
        const Image8 out = toImage8(image, channels);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < image.color.size(); ++i)
            for (int c = 0; c < channels; ++c)
                wrong += out.pixels[i * std::size_t(channels) + std::size_t(c)] != quantizeUnorm8(image.color[i][c]);
        EXPECT_EQ(wrong, 0u) << channels << " channels";
    }
}
