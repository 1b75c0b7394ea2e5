// The row conversion to half (F16C where the CPU has it) against halfBits, value for value, on the
// floats where a conversion goes wrong if it goes wrong anywhere: every half's own value and its
// float neighbours, the midpoints between halves (ties) and theirs, float subnormals, the overflow
// edge, infinities and NaNs of many payloads; with flush-to-zero and denormals-are-zero off and on
// (the render threads set them), and counts that leave every tail length.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <xmmintrin.h>
#include <pmmintrin.h>

#include "toon/image/exr_channel_writer.hpp"
#include "toon/image/half_rows.hpp"

using namespace celray;

namespace {

float floatOf(std::uint32_t b) {
    float f;
    std::memcpy(&f, &b, sizeof f);
    return f;
}
std::uint32_t bitsOf(float f) {
    std::uint32_t b;
    std::memcpy(&b, &f, sizeof b);
    return b;
}

// The float value of a finite half (sign, exponent, mantissa), exactly.
float halfValue(std::uint16_t h) {
    const int exponent = (h >> 10) & 0x1f, mantissa = h & 0x3ff;
    const float magnitude = exponent == 0 ? std::ldexp(float(mantissa), -24) : std::ldexp(float(mantissa | 0x400), exponent - 25);
    return (h & 0x8000) ? -magnitude : magnitude;
}

std::vector<float> densePatterns() {
    std::vector<float> values;
    auto addAround = [&](float f) {
        const std::uint32_t b = bitsOf(f);
        for (std::uint32_t d = 0; d <= 2; ++d) {
            values.push_back(floatOf(b + d));
            values.push_back(floatOf(b - d));
        }
    };
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        if (((h >> 10) & 0x1f) == 0x1f) continue;  // inf and NaN below
        const float value = halfValue(std::uint16_t(h));
        addAround(value);
        const std::uint16_t next = std::uint16_t(h + 1);
        if (((next >> 10) & 0x1f) != 0x1f && (next & 0x8000) == (h & 0x8000))
            addAround(0.5f * value + 0.5f * halfValue(next));  // exact: the tie between two halves
    }
    addAround(65520.0f), addAround(-65520.0f);  // where rounding overflows to infinity
    for (std::uint32_t m = 0; m < 0x800000u; m += 0x1fffu) values.push_back(floatOf(m)), values.push_back(floatOf(0x80000000u | m));  // float subnormals
    for (const std::uint32_t top : {0x7f800000u, 0xff800000u})
        for (std::uint32_t payload = 0; payload < 0x800000u; payload = payload * 3 + 1) values.push_back(floatOf(top | payload));  // inf, NaNs
    values.push_back(floatOf(0x7fffffffu)), values.push_back(floatOf(0xffffffffu));
    values.push_back(std::numeric_limits<float>::max()), values.push_back(-std::numeric_limits<float>::max());
    return values;
}

TEST(HalfRows, EveryVariantGivesHalfBitsOnTheDensePatterns) {
    const std::vector<float> values = densePatterns();
    ASSERT_GT(values.size(), 500000u);
    std::vector<std::uint16_t> want(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) want[i] = halfBits(values[i]);
    const unsigned savedMxcsr = _mm_getcsr();
    const auto variants = halfRowVariants();
    for (const bool flushed : {false, true}) {
        _MM_SET_FLUSH_ZERO_MODE(flushed ? _MM_FLUSH_ZERO_ON : _MM_FLUSH_ZERO_OFF);
        _MM_SET_DENORMALS_ZERO_MODE(flushed ? _MM_DENORMALS_ZERO_ON : _MM_DENORMALS_ZERO_OFF);
        for (std::size_t v = 0; v < variants.size(); ++v) {
            std::vector<std::uint16_t> got(values.size() + 1, 0xabcd);
            variants[v](values.data(), values.size(), got.data());
            for (std::size_t i = 0; i < values.size(); ++i)
                ASSERT_EQ(got[i], want[i]) << "variant " << v << " ftz/daz " << flushed << " float bits " << std::hex << bitsOf(values[i]);
            EXPECT_EQ(got[values.size()], 0xabcd) << "writes no further than count";
        }
        std::vector<std::uint16_t> got(values.size());
        halfRow(values.data(), values.size(), got.data());
        EXPECT_EQ(got, want) << "the chosen variant";
    }
    _mm_setcsr(savedMxcsr);
}

TEST(HalfRows, EveryTailLengthAndOffset) {
    const std::vector<float> values = densePatterns();
    for (const HalfRowFunction variant : halfRowVariants())
        for (std::size_t offset = 0; offset < 3; ++offset)
            for (std::size_t count = 0; count <= 40; ++count) {
                std::vector<std::uint16_t> got(count + 1, 0x1234);
                variant(values.data() + 1000 + offset, count, got.data());
                for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(got[i], halfBits(values[1000 + offset + i])) << count << " " << i;
                ASSERT_EQ(got[count], 0x1234) << count;
            }
}

TEST(HalfRows, BaselineIsAlwaysOffered) {
    // The last variant is the baseline: the scalar halfBits on any CPU.
    const auto variants = halfRowVariants();
    ASSERT_FALSE(variants.empty());
    const float nan = floatOf(0x7fc01234u);
    std::uint16_t h = 0;
    variants.back()(&nan, 1, &h);
    EXPECT_EQ(h, 0x7e00u);
}

}  // namespace

namespace {

TEST(HalfRows, EveryHalfWidensExactlyAndRoundTrips) {
    std::vector<std::uint16_t> all(0x10000);
    for (std::uint32_t h = 0; h < 0x10000u; ++h) all[h] = std::uint16_t(h);
    std::vector<float> wide(all.size());
    floatRow(all.data(), all.size(), wide.data());
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        const float scalar = floatOfHalf(std::uint16_t(h));
        ASSERT_EQ(bitsOf(wide[h]), bitsOf(scalar)) << std::hex << h;
        const bool nan = ((h >> 10) & 0x1f) == 0x1f && (h & 0x3ff);
        if (nan) {
            ASSERT_TRUE(std::isnan(scalar)) << std::hex << h;
            ASSERT_EQ(halfBits(scalar), (h & 0x8000) | 0x7e00) << "NaN of the same sign: " << std::hex << h;
        } else {
            if (((h >> 10) & 0x1f) != 0x1f) {
                ASSERT_EQ(scalar, halfValue(std::uint16_t(h))) << std::hex << h;
            }
            ASSERT_EQ(halfBits(scalar), h) << "every non-NaN half round-trips: " << std::hex << h;
        }
    }
    EXPECT_EQ(halfBits(floatOfHalf(0x7e00)), 0x7e00u);
    EXPECT_EQ(halfBits(floatOfHalf(0xfe00)), 0xfe00u);
}

}  // namespace
