// The texture reader both back ends share: where texels land (v up), the wrap modes, the colour
// rule for 8-bit and floating-point images, filtering over a footprint, and clear errors.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/image/texture_sampler.hpp"
#include <celray/error.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// 4x2 texels, rows top first as image files store them: the top row red, green, blue, white; the
// bottom row black, grey 128, yellow, cyan.
Image8 smallImage() {
    Image8 image;
    image.width = 4;
    image.height = 2;
    image.channels = 3;
    image.pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255,  //
                    0, 0, 0, 128, 128, 128, 255, 255, 0, 0, 255, 255};
    return image;
}

TextureRef refTo(const std::string& path, TextureWrap s = TextureWrap::Repeat, TextureWrap t = TextureWrap::Repeat) {
    TextureRef ref;
    ref.path = path;
    ref.wrapS = s;
    ref.wrapT = t;
    return ref;
}

// A texel's centre, in texture coordinates with v up.
TextureFootprint at(float u, float v) {
    TextureFootprint f;
    f.uv = glm::vec2(u, v);
    f.dx = glm::vec2(1e-4f, 0.0f);  // far below a texel: the finest level, bilinear
    f.dy = glm::vec2(0.0f, 1e-4f);
    return f;
}

void expectColour(const glm::vec3& got, const glm::vec3& want, const char* what) {
    EXPECT_NEAR(got.r, want.r, 1.5f / 255.0f) << what;
    EXPECT_NEAR(got.g, want.g, 1.5f / 255.0f) << what;
    EXPECT_NEAR(got.b, want.b, 1.5f / 255.0f) << what;
}

}  // namespace

TEST(TextureSampler, TexelCentresGiveTheStoredColoursWithVUp) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    TextureSampler sampler;
    const int t = sampler.add(refTo(dir.file("small.png")));
    // v = 0.75: the top row; v = 0.25: the bottom row.
    expectColour(sampler.sample(t, at(0.125f, 0.75f)), {1, 0, 0}, "top left");
    expectColour(sampler.sample(t, at(0.875f, 0.75f)), {1, 1, 1}, "top right");
    expectColour(sampler.sample(t, at(0.125f, 0.25f)), {0, 0, 0}, "bottom left");
    expectColour(sampler.sample(t, at(0.375f, 0.25f)), {128 / 255.0f, 128 / 255.0f, 128 / 255.0f}, "grey as stored");
    // Between two texels: bilinear.
    expectColour(sampler.sample(t, at(0.25f, 0.75f)), {0.5f, 0.5f, 0}, "red-green midpoint");
}

TEST(TextureSampler, WrapModes) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    TextureSampler sampler;
    const int repeat = sampler.add(refTo(dir.file("small.png")));
    const int clamp = sampler.add(refTo(dir.file("small.png"), TextureWrap::Clamp, TextureWrap::Clamp));
    const int mirror = sampler.add(refTo(dir.file("small.png"), TextureWrap::Mirror, TextureWrap::Repeat));
    EXPECT_EQ(sampler.add(refTo(dir.file("small.png"))), repeat);  // the same file and modes: one texture
    EXPECT_EQ(sampler.size(), 3u);
    expectColour(sampler.sample(repeat, at(1.125f, 0.75f)), {1, 0, 0}, "repeat: u + 1");
    expectColour(sampler.sample(repeat, at(-0.875f, -0.25f)), {1, 0, 0}, "repeat: negative");
    expectColour(sampler.sample(clamp, at(3.0f, 0.75f)), {1, 1, 1}, "clamp: the right edge");
    expectColour(sampler.sample(clamp, at(-2.0f, -5.0f)), {0, 0, 0}, "clamp: the bottom-left corner");
    expectColour(sampler.sample(mirror, at(1.125f, 0.75f)), {1, 1, 1}, "mirror: u = 1.125 reads u = 0.875");
    expectColour(sampler.sample(mirror, at(1.875f, 0.75f)), {1, 0, 0}, "mirror: u = 1.875 reads u = 0.125");
}

TEST(TextureSampler, AWideFootprintAveragesTheImage) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    TextureSampler sampler;
    const int t = sampler.add(refTo(dir.file("small.png")));
    TextureFootprint f;
    f.uv = glm::vec2(0.5f, 0.5f);
    f.dx = glm::vec2(4.0f, 0.0f);
    f.dy = glm::vec2(0.0f, 4.0f);
    // The coarsest level is the mean of all eight texels.
    const Image8 image = smallImage();
    glm::vec3 mean(0.0f);
    for (int i = 0; i < 8; ++i) mean += glm::vec3(image.pixels[3 * i], image.pixels[3 * i + 1], image.pixels[3 * i + 2]) / 255.0f;
    expectColour(sampler.sample(t, f), mean / 8.0f, "mean");
}

TEST(TextureSampler, SameFootprintSameColour) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    TextureSampler a, b;
    const int ta = a.add(refTo(dir.file("small.png"))), tb = b.add(refTo(dir.file("small.png")));
    TextureFootprint f;
    f.uv = glm::vec2(0.31f, 0.62f);
    f.dx = glm::vec2(0.07f, 0.01f);
    f.dy = glm::vec2(-0.02f, 0.05f);
    const glm::vec3 first = a.sample(ta, f);
    EXPECT_EQ(first, a.sample(ta, f));
    EXPECT_EQ(first, b.sample(tb, f));
}

TEST(TextureSampler, FloatingPointImagesAreEncodedToSrgb) {
    TempDir dir;
    Image image(2, 2);  // linear light, 0.2 everywhere
    image.color.assign(4, glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));
    writeImage(image, dir.file("linear.exr"));
    TextureSampler sampler;
    const int t = sampler.add(refTo(dir.file("linear.exr")));
    const float encoded = encodeSrgb(0.2f);
    EXPECT_NEAR(encoded, 0.4845f, 1e-3f);
    expectColour(sampler.sample(t, at(0.25f, 0.25f)), glm::vec3(encoded), "sRGB-encoded");
    const TextureImage upload = readTextureImage(refTo(dir.file("linear.exr")));
    ASSERT_EQ(upload.floats.size(), 16u);
    EXPECT_TRUE(upload.bytes.empty());
    EXPECT_NEAR(upload.floats[0], encoded, 1e-6f);
    EXPECT_EQ(upload.floats[3], 1.0f);
}

TEST(TextureSampler, UploadImageRowsRunBottomFirst) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    const TextureImage upload = readTextureImage(refTo(dir.file("small.png")));
    ASSERT_EQ(upload.width, 4);
    ASSERT_EQ(upload.height, 2);
    ASSERT_EQ(upload.bytes.size(), 32u);
    // First texel uploaded: the image's bottom-left (black); the second row starts with red.
    EXPECT_EQ(upload.bytes[0], 0);
    EXPECT_EQ(upload.bytes[3], 255);
    EXPECT_EQ(upload.bytes[16], 255);
    EXPECT_EQ(upload.bytes[17], 0);
    EXPECT_EQ(upload.bytes[4 * 1 + 0], 128);  // grey as stored, not decoded
}

TEST(TextureSampler, EmbeddedImagesReadFromMemory) {
    TempDir dir;
    writeImage(smallImage(), dir.file("small.png"));
    std::vector<unsigned char> bytes;
    {
        std::FILE* f = std::fopen(dir.file("small.png").c_str(), "rb");
        ASSERT_NE(f, nullptr);
        int c;
        while ((c = std::fgetc(f)) != EOF) bytes.push_back(static_cast<unsigned char>(c));
        std::fclose(f);
    }
    TextureRef ref = refTo("model.glb#image0");
    ref.encoded = std::make_shared<const std::vector<unsigned char>>(bytes);
    TextureSampler sampler;
    const int t = sampler.add(ref);
    expectColour(sampler.sample(t, at(0.625f, 0.75f)), {0, 0, 1}, "embedded: top row, third texel");
    const TextureImage upload = readTextureImage(ref);
    EXPECT_EQ(upload.width, 4);
    EXPECT_EQ(upload.bytes[4 * 2 + 0], 255);  // bottom row, third texel: yellow
    EXPECT_EQ(upload.bytes[4 * 2 + 2], 0);
}

TEST(TextureSampler, UnreadableFilesAreOneLineErrorsNamingThem) {
    TempDir dir;
    writeText(dir.file("not_an_image.png"), "hello");
    for (const std::string& path : {dir.file("missing.png"), dir.file("not_an_image.png"), dir.path()}) {
        TextureSampler sampler;
        try {
            sampler.add(refTo(path));
            ADD_FAILURE() << path << " was accepted";
        } catch (const Error& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind(path + ": cannot read the texture", 0), 0u) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
        EXPECT_THROW(readTextureImage(refTo(path)), Error);
    }
}
