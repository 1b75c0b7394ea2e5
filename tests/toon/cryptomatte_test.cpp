// Cryptomatte's ids and ranking against the specification's own numbers, and the coverage of a
// wide reconstruction filter against the filter's weights summed sample by sample in two
// dimensions (the ranking sums them separably, row runs first).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include <gtest/gtest.h>

#include "toon/image/cryptomatte.hpp"

using namespace celray;

namespace {
std::uint32_t bitsOf(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

constexpr std::uint32_t kNone = kNoCryptomatteName;

// A fixed pseudo-random frame of names 0..names-1 and background, in blobs (runs along x and y,
// as objects leave them) with isolated samples in between.
std::vector<std::uint32_t> blobSamples(int width, int height, int samples, std::uint32_t names) {
    const int sw = width * samples, sh = height * samples;
    std::vector<std::uint32_t> keys(std::size_t(sw) * std::size_t(sh));
    std::uint32_t state = 12345u;
    for (int y = 0; y < sh; ++y)
        for (int x = 0; x < sw; ++x) {
            state = state * 1664525u + 1013904223u;
            std::uint32_t name = std::uint32_t((x / 5 + 2 * (y / 3)) % int(names + 1));
            if ((state >> 24) < 40) name = (state >> 8) % (names + 1);
            const std::size_t pixel = std::size_t(y / samples) * std::size_t(width) + std::size_t(x / samples);
            const std::size_t k = pixel * std::size_t(samples * samples) + std::size_t(y % samples * samples + x % samples);
            keys[k] = name == names ? kNone : name;
        }
    return keys;
}

struct Ranks {
    std::vector<std::pair<float, float>> pairs;  // (id, coverage) by rank, as the layers hold them
};

// Six ranks of pixel p; a layer the image does not have reads as empty ranks, as a reader takes it.
Ranks ranksOf(const ChannelImage& image, const std::string& type, std::size_t p) {
    Ranks out;
    for (const char* layer : {"00", "01", "02"}) {
        const std::string base = type + layer + ".";
        const auto at = [&](const char* channel) {
            const std::vector<float>* plane = image.find(base + channel);
            return plane ? (*plane)[p] : 0.0f;
        };
        out.pairs.emplace_back(at("R"), at("G"));
        out.pairs.emplace_back(at("B"), at("A"));
    }
    return out;
}

// The layers <type>00, 01, ... the image has, each with all four channels (0 if a channel is missing).
int layersOf(const ChannelImage& image, const std::string& type) {
    int layers = 0;
    while (true) {
        char suffix[4];
        std::snprintf(suffix, sizeof suffix, "%02d", layers);
        int channels = 0;
        for (const char* c : {".R", ".G", ".B", ".A"}) channels += image.find(type + suffix + c) != nullptr;
        if (channels == 0) return layers;
        if (channels != 4) return 0;
        ++layers;
    }
}

// The layers Cryptomatte needs for pixels of at most `ranks` names: two ranks a layer, at least one.
int layersFor(std::size_t ranks) { return std::max(1, int(std::min<std::size_t>(ranks, 6) + 1) / 2); }

// The expected ranks of one pixel from each name's weight: heaviest first, equal weights by id bits.
Ranks expectedRanks(const std::map<std::uint32_t, double>& weights, const std::vector<std::string>& names) {
    std::vector<std::pair<double, float>> sorted;
    for (const auto& [name, w] : weights) sorted.emplace_back(w, cryptomatteId(names[name]));
    std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : bitsOf(a.second) < bitsOf(b.second);
    });
    Ranks out;
    for (std::size_t r = 0; r < 6; ++r)
        out.pairs.emplace_back(r < sorted.size() ? sorted[r].second : 0.0f, r < sorted.size() ? float(sorted[r].first) : 0.0f);
    return out;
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
    const std::vector<std::uint32_t> keys = {0, 1, 1, none, 2, 2, 2, 2};
    // No pixel has more than two names: one layer, no planes of empty ranks.
    EXPECT_EQ(addCryptomatte(image, "CryptoTest", names, CryptomatteSamples{2, 1, 2, keys.data(), nullptr}, nullptr), 1);
    ASSERT_EQ(image.names.size(), 4u);
    EXPECT_EQ(image.names[0], "CryptoTest00.R");
    EXPECT_EQ(image.names[3], "CryptoTest00.A");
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
    EXPECT_EQ(image.attribute("cryptomatte/" + key + "/manifest"), cryptomatteManifest(names));  // every name, ranked or not
}

TEST(Cryptomatte, WritesAsManyLayersAsThePixelsNeedRanks) {
    const std::uint32_t none = kNoCryptomatteName;
    const std::vector<std::string> names = {"a", "b", "c", "d", "e", "f", "g", "h", "i"};
    // One pixel of 3x3 samples holding `distinct` names (the rest background); the others empty.
    for (std::uint32_t distinct = 0; distinct <= 9; ++distinct) {
        std::vector<std::uint32_t> keys(9 * 3, none);
        for (std::uint32_t k = 0; k < distinct; ++k) keys[9 + k] = k;
        ChannelImage image;
        image.width = 3;
        image.height = 1;
        const int layers = addCryptomatte(image, "CryptoCount", names, CryptomatteSamples{3, 1, 3, keys.data(), nullptr}, nullptr);
        EXPECT_EQ(layers, layersFor(distinct)) << distinct << " names";
        EXPECT_EQ(layersOf(image, "CryptoCount"), layers) << distinct << " names";
        EXPECT_EQ(image.names.size(), std::size_t(layers) * 4) << distinct << " names";
        const Ranks ranks = ranksOf(image, "CryptoCount", 1);
        for (std::size_t r = 0; r < 6; ++r) EXPECT_EQ(ranks.pairs[r].second, r < distinct ? 1.0f / 9.0f : 0.0f) << distinct << " rank " << r;
        EXPECT_EQ(image.attribute("cryptomatte/" + cryptomatteKey("CryptoCount") + "/manifest"), cryptomatteManifest(names));
    }
}

TEST(Cryptomatte, ThePixelBoxCountsEachPixelsOwnSamplesThroughTheKeyTable) {
    const int width = 9, height = 7, s = 3;
    const std::vector<std::string> names = {"n0", "n1", "n2", "n3"};
    // Keys 0..7 name n(key / 2): the table merges keys as equal object names merge.
    const std::vector<std::uint32_t> table = {0, 0, 1, 1, 2, 2, 3, 3};
    std::vector<std::uint32_t> keys = blobSamples(width, height, s, 8);
    ChannelImage image;
    image.width = width;
    image.height = height;
    const int layers = addCryptomatte(image, "CryptoBox", names, CryptomatteSamples{width, height, s, keys.data(), table.data()}, nullptr);
    int mixed = 0;
    std::size_t mostNames = 0;
    for (std::size_t p = 0; p < std::size_t(width * height); ++p) {
        std::map<std::uint32_t, double> counts;
        for (int k = 0; k < s * s; ++k) {
            const std::uint32_t key = keys[p * std::size_t(s * s) + std::size_t(k)];
            if (key != kNone) counts[table[key]] += 1.0;
        }
        mixed += counts.size() > 1;
        mostNames = std::max(mostNames, counts.size());
        const Ranks expected = expectedRanks(counts, names), got = ranksOf(image, "CryptoBox", p);
        for (std::size_t r = 0; r < 6; ++r) {
            // Exactly count / s^2, as a box filter of the pixel's own samples gives it.
            const float coverage = r < counts.size() ? float(int(expected.pairs[r].second)) * (1.0f / float(s * s)) : 0.0f;
            EXPECT_EQ(bitsOf(got.pairs[r].first), bitsOf(expected.pairs[r].first)) << "pixel " << p << " rank " << r;
            EXPECT_EQ(got.pairs[r].second, coverage) << "pixel " << p << " rank " << r;
        }
    }
    EXPECT_GT(mixed, 10) << "the frame has pixels of several names";
    EXPECT_EQ(layers, layersFor(mostNames));
    EXPECT_EQ(layersOf(image, "CryptoBox"), layers);
}

TEST(Cryptomatte, AWideFilterWeighsEverySampleOfItsFootprintAndSumsToOne) {
    const int width = 11, height = 8, s = 2;
    const std::vector<std::string> names = {"red", "green", "blue"};
    const std::vector<std::uint32_t> keys = blobSamples(width, height, s, 3);
    for (const PixelFilter filter : {PixelFilter{FilterType::Gaussian, 5.0f}, PixelFilter{FilterType::BlackmanHarris, 3.0f},
                                     PixelFilter{FilterType::Box, 2.0f}}) {
        const FilterTaps taps = filterTaps(filter, s);
        ChannelImage image;
        image.width = width;
        image.height = height;
        const int layers = addCryptomatte(image, "CryptoWide", names, CryptomatteSamples{width, height, s, keys.data(), nullptr}, &taps);
        int fractional = 0;
        std::size_t mostNames = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                // The 2-D weight of every sample of the frame for this pixel, straight from the
                // filter's definition at the sample's offset from the pixel centre.
                std::map<std::uint32_t, double> weights;
                double total = 0.0, background = 0.0;
                for (int sy = 0; sy < height * s; ++sy)
                    for (int sx = 0; sx < width * s; ++sx) {
                        const double dx = (sx + 0.5) / s - (x + 0.5), dy = (sy + 0.5) / s - (y + 0.5);
                        const double w = double(float(filterWeight(filter, dx))) * double(float(filterWeight(filter, dy)));
                        if (w <= 0.0) continue;
                        const std::size_t pixel = std::size_t(sy / s) * std::size_t(width) + std::size_t(sx / s);
                        const std::uint32_t key = keys[pixel * std::size_t(s * s) + std::size_t(sy % s * s + sx % s)];
                        total += w;
                        if (key == kNone)
                            background += w;
                        else
                            weights[key] += w;
                    }
                for (auto& entry : weights) entry.second /= total;
                mostNames = std::max(mostNames, weights.size());
                const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
                const Ranks expected = expectedRanks(weights, names), got = ranksOf(image, "CryptoWide", p);
                double sum = background / total;
                for (std::size_t r = 0; r < 6; ++r) {
                    const auto nearTie = [&](std::size_t a, std::size_t b) {
                        return b < weights.size() && std::abs(expected.pairs[a].second - expected.pairs[b].second) < 1e-6f;
                    };
                    if (r < weights.size() && (nearTie(r, r + 1) || (r > 0 && nearTie(r, r - 1)))) continue;  // either order is right
                    EXPECT_EQ(bitsOf(got.pairs[r].first), bitsOf(expected.pairs[r].first)) << filterTypeName(filter.type) << " pixel " << x << "," << y << " rank " << r;
                    EXPECT_NEAR(got.pairs[r].second, expected.pairs[r].second, 1e-6f) << filterTypeName(filter.type) << " pixel " << x << "," << y;
                }
                for (const auto& pair : got.pairs) sum += pair.second;
                if (weights.size() <= 6) {
                    EXPECT_NEAR(sum, 1.0, 1e-6) << "coverages and background make the whole pixel";
                }
                fractional += got.pairs[0].second > 0.0f && got.pairs[0].second < 1.0f;
            }
        EXPECT_GT(fractional, width * height / 2) << "a wide filter blends neighbouring names";
        EXPECT_EQ(layers, layersFor(mostNames)) << filterTypeName(filter.type);
        EXPECT_EQ(layersOf(image, "CryptoWide"), layers) << filterTypeName(filter.type);
    }
}

// The ranks made a row at a time (what the render passes write, with no plane past rank 0) are the
// planes addCryptomatte makes, bit for bit, for the pixel box and a wide filter, over pixels where
// up to eight names meet (three and four layers).
TEST(Cryptomatte, RanksMadeRowByRowAreTheLayersPlanes) {
    const int width = 23, height = 9, s = 4;
    const std::vector<std::string> names = {"n0", "n1", "n2", "n3", "n4", "n5", "n6", "n7"};
    const std::vector<std::uint32_t> keys = blobSamples(width, height, s, 8);
    const FilterTaps taps = filterTaps(PixelFilter{FilterType::Gaussian, 6.0f}, s);
    for (const FilterTaps* filter : {static_cast<const FilterTaps*>(nullptr), &taps}) {
        const CryptomatteSamples samples{width, height, s, keys.data(), nullptr};
        ChannelImage image;
        image.width = width;
        image.height = height;
        const int layers = addCryptomatte(image, "CryptoRows", names, samples, filter, 8);
        const CryptomatteRanks ranks = rankCryptomatte("CryptoRows", names, samples, filter, 8);
        EXPECT_EQ(ranks.layers, layers);
        EXPECT_GE(layers, 3) << "the blobs meet in threes";
        ASSERT_EQ(ranks.channels(), image.names.size());
        std::vector<float> row(static_cast<std::size_t>(width));
        for (std::size_t c = 0; c < ranks.channels(); ++c) {
            EXPECT_EQ(ranks.channelName(c), image.names[c]);
            for (int y = 0; y < height; ++y) {
                std::fill(row.begin(), row.end(), -7.0f);  // every value written, none left
                ranks.row(c, y, row.data());
                EXPECT_TRUE(std::memcmp(row.data(), image.planes[c].data() + std::size_t(y) * std::size_t(width), row.size() * sizeof(float)) == 0)
                    << image.names[c] << " row " << y;
            }
        }
        EXPECT_EQ(ranks.attributes, image.attributes);
    }
}
