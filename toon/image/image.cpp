#include <celray/image.hpp>

#include <algorithm>
#include <cstdint>

#include "toon/shading/toon_shading.hpp"

namespace celray {

namespace {

// quantizeUnorm8 (toon/shading) in a branch-free form the compiler vectorises, byte for byte the
// same (tests/toon/image_file_test holds them equal): NaN and values <= 0 give 0, values >= 1 give
// 255, and adding then taking away 2^23 rounds a value in [0, 255] to the nearest integer, ties to
// even, exactly as lrint does in the default rounding mode (at 2^23 a float's step is 1).
inline std::uint8_t quantizeLane(float value) {
    float scaled = value > 0.0f ? value * 255.0f : 0.0f;
    scaled = value >= 1.0f ? 255.0f : scaled;
    const float rounded = (scaled + 8388608.0f) - 8388608.0f;
    return std::uint8_t(int(rounded));
}

// Whole RGBA pixels: `count` pixels of four floats to four bytes each (contiguous, so it vectorises).
void quantizeRgba(const float* in, std::uint8_t* out, std::size_t count) {
    for (std::size_t k = 0; k < count * 4; ++k) out[k] = quantizeLane(in[k]);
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

}  // namespace celray
