#include <celray/image.hpp>

#include "toon/shading/toon_shading.hpp"

namespace celray {

Image8 toImage8(const Image& image, int channels) {
    Image8 out;
    out.width = image.width;
    out.height = image.height;
    out.channels = channels;
    out.pixels.resize(std::size_t(out.width) * std::size_t(out.height) * std::size_t(channels));
    for (std::size_t i = 0; i < image.color.size(); ++i)
        for (int c = 0; c < channels; ++c) out.pixels[i * channels + c] = quantizeUnorm8(image.color[i][c]);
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
