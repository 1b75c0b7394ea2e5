// Cryptomatte's ids and ranking against the specification's own numbers.
#include <cstring>

#include <gtest/gtest.h>

#include "toon/image/cryptomatte.hpp"

using namespace celray;

namespace {
std::uint32_t bitsOf(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}
}  // namespace

TEST(Cryptomatte, MurmurHash3MatchesPublishedValues) {
    EXPECT_EQ(murmurHash3_x86_32("", 0), 0u);
    EXPECT_EQ(murmurHash3_x86_32("", 1), 0x514e28b7u);
    EXPECT_EQ(murmurHash3_x86_32("hello", 0), 0x248bfa47u);
    EXPECT_EQ(murmurHash3_x86_32("The quick brown fox jumps over the lazy dog", 0), 0x2e4ff723u);
}

TEST(Cryptomatte, ManifestIdsAreTheSpecificationsExamples) {
    // The specification's example manifest: {"bunny":"13851a76", "default":"42c9679f"} and
    // {"bunny_porcelain_mat":"b24b26d4"}.
    EXPECT_EQ(cryptomatteHex(cryptomatteId("bunny")), "13851a76");
    EXPECT_EQ(cryptomatteHex(cryptomatteId("default")), "42c9679f");
    EXPECT_EQ(cryptomatteHex(cryptomatteId("bunny_porcelain_mat")), "b24b26d4");
    EXPECT_EQ(cryptomatteManifest({"default", "bunny"}), R"({"bunny":"13851a76","default":"42c9679f"})");
    EXPECT_EQ(cryptomatteManifest({"a\"b"}).substr(0, 7), R"({"a\"b")");
}

TEST(Cryptomatte, TheExponentIsClampedSoNoIdIsZeroDenormalInfOrNan) {
    EXPECT_EQ(bitsOf(cryptomatteId(std::uint32_t(0))), 0x00800000u);
    EXPECT_EQ(bitsOf(cryptomatteId(0x007fffffu)), 0x00ffffffu);
    EXPECT_EQ(bitsOf(cryptomatteId(0x7f800000u)), 0x7f000000u);
    EXPECT_EQ(bitsOf(cryptomatteId(0xffc12345u)), 0xff412345u);
    EXPECT_EQ(bitsOf(cryptomatteId(0x3f800000u)), 0x3f800000u);  // an ordinary exponent is kept
}

TEST(Cryptomatte, RanksByCoverageWithBackgroundInTheWeight) {
    ChannelImage image;
    image.width = 2;
    image.height = 1;
    const std::vector<std::string> names = {"a", "b", "c"};
    const std::uint32_t none = kNoCryptomatteName;
    // Pixel 0: a, b, b, background. Pixel 1: c four times.
    addCryptomatte(image, "CryptoTest", names, {0, 1, 1, none, 2, 2, 2, 2}, 4);
    ASSERT_EQ(image.names.size(), 12u);
    EXPECT_EQ(image.names[0], "CryptoTest00.R");
    EXPECT_EQ(image.names[11], "CryptoTest02.A");
    const auto& r = *image.find("CryptoTest00.R");
    const auto& g = *image.find("CryptoTest00.G");
    const auto& b = *image.find("CryptoTest00.B");
    const auto& a = *image.find("CryptoTest00.A");
    EXPECT_EQ(r[0], cryptomatteId("b"));
    EXPECT_EQ(g[0], 0.5f);
    EXPECT_EQ(b[0], cryptomatteId("a"));
    EXPECT_EQ(a[0], 0.25f);
    EXPECT_EQ(r[1], cryptomatteId("c"));
    EXPECT_EQ(g[1], 1.0f);
    EXPECT_EQ(b[1], 0.0f);  // no second rank
    EXPECT_EQ(a[1], 0.0f);
    const std::string key = cryptomatteKey("CryptoTest");
    EXPECT_EQ(key.size(), 7u);
    EXPECT_EQ(image.attribute("cryptomatte/" + key + "/name"), "CryptoTest");
    EXPECT_EQ(image.attribute("cryptomatte/" + key + "/hash"), "MurmurHash3_32");
    EXPECT_EQ(image.attribute("cryptomatte/" + key + "/conversion"), "uint32_to_float32");
}
