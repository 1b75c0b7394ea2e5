// Image output: the format follows the extension, 8-bit files hold what an RGBA8 framebuffer holds,
// float files keep the unclamped linear values.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>
#include <celray/error.hpp>

using namespace celray;
using namespace celray::testing;

namespace {
Image gradient() {
    Image fb(7, 3);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            fb.color[fb.index(x, y)] = glm::vec4(x / 4.0f, y * 0.37f, -0.5f + x * 0.3f, 1.0f);  // beyond [0, 1] on purpose
    return fb;
}
}  // namespace

TEST(ImageFile, EightBitFormatsHoldClampedRoundedValuesTopRowFirst) {
    TempDir dir;
    const Image fb = gradient();
    for (const char* name : {"a.png", "a.tif"}) {
        writeImage(fb, dir.file(name));
        const Image8 back = readImage8(dir.file(name));
        ASSERT_EQ(back.width, 7);
        ASSERT_EQ(back.height, 3);
        ASSERT_EQ(back.channels, 3);
        for (int y = 0; y < 3; ++y)
            for (int x = 0; x < 7; ++x)
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(back.at(x, y)[c], quantizeUnorm8(fb.color[fb.index(x, y)][c])) << name << " " << x << "," << y;
    }
}

TEST(ImageFile, JpegIsWrittenAndReadable) {
    TempDir dir;
    writeImage(gradient(), dir.file("a.jpg"));
    EXPECT_EQ(readImage8(dir.file("a.jpg")).width, 7);
}

TEST(ImageFile, ExrKeepsUnclampedLinearValues) {
    TempDir dir;
    const Image fb = gradient();
    writeImage(fb, dir.file("a.exr"));
    auto in = OIIO::ImageInput::open(dir.file("a.exr"));
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().nchannels, 4);
    std::vector<float> pixels(7 * 3 * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
    for (std::size_t i = 0; i < fb.color.size(); ++i)
        for (int c = 0; c < 4; ++c) EXPECT_EQ(pixels[i * 4 + c], fb.color[i][c]);
    EXPECT_GT(pixels[6 * 4], 1.0f);
    EXPECT_LT(pixels[2], 0.0f);
}

TEST(ImageFile, HdrHoldsFloatRgb) {
    // Radiance HDR has no alpha channel: the RGB of each pixel is written, unclamped above 1.
    TempDir dir;
    const Image fb = gradient();
    for (const char* name : {"a.hdr"}) {
        writeImage(fb, dir.file(name));
        auto in = OIIO::ImageInput::open(dir.file(name));
        ASSERT_TRUE(in) << name;
        ASSERT_EQ(in->spec().nchannels, 3) << name;
        std::vector<float> pixels(7 * 3 * 3);
        ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data())) << name;
        // The three share one exponent (8-bit mantissas): close, not exact. A negative value, which
        // the format cannot hold, is written as 0.
        for (std::size_t i = 0; i < fb.color.size(); ++i) {
            const float largest = std::max({fb.color[i].r, fb.color[i].g, fb.color[i].b});
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(pixels[i * 3 + c], std::max(fb.color[i][c], 0.0f), largest / 128.0f) << name << " pixel " << i << " channel " << c;
        }
        EXPECT_GT(pixels[6 * 3], 1.0f);
    }
}

TEST(ImageFile, EightBitImagesGoToExrAsFloatRgbaWithAlphaOne) {
    // What the raster version writes to .exr: the same float RGBA a render writes, not half floats.
    TempDir dir;
    Image8 image;
    image.width = 2;
    image.height = 1;
    image.channels = 3;
    image.pixels = {0, 51, 255, 128, 1, 2};
    writeImage(image, dir.file("a.exr"));
    auto in = OIIO::ImageInput::open(dir.file("a.exr"));
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().nchannels, 4);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().alpha_channel, 3);
    std::vector<float> pixels(2 * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
    EXPECT_EQ(pixels, (std::vector<float>{0.0f, 51 / 255.0f, 1.0f, 1.0f, 128 / 255.0f, 1 / 255.0f, 2 / 255.0f, 1.0f}));
}

TEST(ImageFile, UnknownExtensionAndMissingFolderAreRefusedUpFront) {
    TempDir dir;
    EXPECT_THROW(checkWritableImagePath(dir.file("a.notaformat")), Error);
    EXPECT_THROW(checkWritableImagePath(dir.file("a")), Error);
    EXPECT_THROW(checkWritableImagePath(dir.file("no/such/folder/a.png")), Error);
    EXPECT_NO_THROW(checkWritableImagePath(dir.file("a.png")));
}

TEST(ImageFile, FailedWriteLeavesThePreviousFileAndNoTemporary) {
    TempDir dir;
    const std::string target = dir.file("keep.png");
    writeText(target, "previous contents");
    Image empty;  // a zero-size image cannot be written
    EXPECT_THROW(writeImage(empty, target), Error);
    std::ifstream in(target);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "previous contents");
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        (void)entry;
        ++files;
    }
    EXPECT_EQ(files, 1);
}
