#include "toon/image/image8_encoding.hpp"

#include <array>

#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/shading/toon_shading.hpp"

namespace celray {

namespace {

// steps[k]: the smallest non-negative float whose encoded byte is at least k (k = 1..255); steps[0]
// is unused. The byte of a value is monotone in it (srgbEncode and the quantisation both are), and
// non-negative floats order like their bit patterns, so a binary search over the bits finds each
// step exactly.
std::array<float, 256> findSteps() {
    std::array<float, 256> steps{};
    const auto byteOf = [](std::uint32_t bits) { return quantizeUnorm8(srgbEncode(glm::uintBitsToFloat(bits))); };
    const std::uint32_t one = glm::floatBitsToUint(1.0f);
    for (int k = 1; k < 256; ++k) {
        std::uint32_t low = 0, high = one;  // byteOf(high) == 255 >= k
        while (low < high) {
            const std::uint32_t mid = low + (high - low) / 2;
            if (byteOf(mid) >= k) high = mid;
            else low = mid + 1;
        }
        steps[std::size_t(k)] = glm::uintBitsToFloat(low);
    }
    return steps;
}

const std::array<float, 256>& srgbSteps() {
    static const std::array<float, 256> steps = findSteps();
    return steps;
}

}  // namespace

std::uint8_t srgbByte(float linear) {
    const std::array<float, 256>& steps = srgbSteps();
    // The largest k with steps[k] <= linear: eight halvings. A NaN compares false at every step: 0.
    unsigned k = 0;
    for (unsigned half = 128; half > 0; half /= 2)
        if (k + half <= 255 && linear >= steps[k + half]) k += half;
    return std::uint8_t(k);
}

Image8 encodeImage8(const Image& image, const ImageEncoding& encoding) {
    Image8 out;
    out.width = image.width;
    out.height = image.height;
    out.channels = encoding.alpha ? 4 : 3;
    out.pixels.resize(image.color.size() * std::size_t(out.channels));
    const bool srgb = encoding.colorSpace == ColorSpace::Srgb;
    if (srgb) srgbSteps();  // built once, before the threads ask for it
    const std::size_t channels = std::size_t(out.channels);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, image.color.size(), 16384), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::vec4 c = image.color[i];
            // The transfer curve applies to straight colour: premultiplied values would bend with alpha.
            glm::vec3 rgb(c);
            if (encoding.alpha) rgb = c.a > 0.0f ? rgb / c.a : glm::vec3(0.0f);
            std::uint8_t* dst = &out.pixels[i * channels];
            for (int k = 0; k < 3; ++k) dst[k] = srgb ? srgbByte(rgb[k]) : quantizeUnorm8(rgb[k]);
            if (encoding.alpha) dst[3] = quantizeUnorm8(c.a);
        }
    });
    return out;
}

}  // namespace celray
