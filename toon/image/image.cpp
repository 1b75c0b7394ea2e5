#include <celray/image.hpp>
#include <celray/image_file.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "toon/shading/toon_shading.hpp"

namespace celray {

namespace {

// Whole RGBA pixels: `count` pixels of four floats to four bytes each, byte for byte what
// quantizeUnorm8 (toon/shading) gives (tests/toon/png_writer_test holds them equal). SSE2, part of
// every x86-64 CPU, 16 values at a time: NaN and values <= 0 give 0 (the compare is false for NaN,
// as in the scalar test), values >= 1 give 255, the rest value * 255 rounded by cvtps2dq in the
// current rounding mode, as lrint rounds. The compiler does not vectorise the scalar form itself
// (its branches on NaN-aware compares stay branches).
void quantizeRgba(const float* in, std::uint8_t* out, std::size_t count) {
    const std::size_t values = count * 4;
    std::size_t k = 0;
#if defined(__SSE2__)
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), top = _mm_set1_ps(255.0f);
    const auto lane = [&](const float* p) {
        const __m128 v = _mm_loadu_ps(p);
        const __m128 scaled = _mm_and_ps(_mm_mul_ps(v, top), _mm_cmpgt_ps(v, zero));
        const __m128 saturated = _mm_cmpge_ps(v, one);
        return _mm_cvtps_epi32(_mm_or_ps(_mm_andnot_ps(saturated, scaled), _mm_and_ps(saturated, top)));
    };
    for (; k + 16 <= values; k += 16) {
        const __m128i low = _mm_packs_epi32(lane(in + k), lane(in + k + 4));        // 0..255 fit int16
        const __m128i high = _mm_packs_epi32(lane(in + k + 8), lane(in + k + 12));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), _mm_packus_epi16(low, high));
    }
#endif
    for (; k < values; ++k) out[k] = quantizeUnorm8(in[k]);
}

}  // namespace

Image8 toImage8(const Image& image, int channels) {
    Image8 out;
    out.width = image.width;
    out.height = image.height;
    out.channels = channels;
    const std::size_t pixels = image.color.size();
    out.pixels.resize(pixels * std::size_t(channels));
    if (pixels == 0) return out;
    const float* in = &image.color.data()->x;
    if (channels == 4) {
        quantizeRgba(in, out.pixels.data(), pixels);
        return out;
    }
    // Fewer channels: a block of RGBA bytes at a time (it stays in the L1 cache), then the first
    // `channels` of each.
    constexpr std::size_t kBlock = 1024;
    std::uint8_t rgba[kBlock * 4];
    for (std::size_t first = 0; first < pixels; first += kBlock) {
        const std::size_t n = std::min(kBlock, pixels - first);
        quantizeRgba(in + first * 4, rgba, n);
        std::uint8_t* dst = out.pixels.data() + first * std::size_t(channels);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < channels; ++c) dst[i * std::size_t(channels) + std::size_t(c)] = rgba[i * 4 + std::size_t(c)];
    }
    return out;
}

Image toImage(const Image8& image) {
    Image out(image.width, image.height);
    const int channels = image.channels;
    for (std::size_t i = 0; i < out.color.size(); ++i) {
        const std::uint8_t* p = &image.pixels[i * std::size_t(channels)];
        glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
        for (int k = 0; k < channels && k < 4; ++k) c[k] = float(p[k]) / 255.0f;
        if (channels == 1) c = glm::vec4(c.r, c.r, c.r, 1.0f);
        out.color[i] = c;
    }
    return out;
}

float srgbEncode(float linear) {
    const double x = std::abs(double(linear));
    const double y = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    return float(std::copysign(y, double(linear)));
}

float srgbDecode(float encoded) {
    const double x = std::abs(double(encoded));
    const double y = x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
    return float(std::copysign(y, double(encoded)));
}

}  // namespace celray
