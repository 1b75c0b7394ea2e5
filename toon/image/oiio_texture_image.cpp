// Inside the image module: a texture's pixels for an upload (the raster version), read by OpenImageIO.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "toon/image/oiio_bounded_read.hpp"
#include "toon/image/oiio_textures.hpp"
#include "toon/image/texture_source.hpp"

namespace celray {

std::string readOiioTextureImage(const TextureRef& texture, TextureImage& out) {
    std::unique_ptr<OIIO::Filesystem::IOMemReader> reader;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // colours as stored, not multiplied by alpha
    std::string name = texture.path;
    if (texture.encoded) {
        reader = std::make_unique<OIIO::Filesystem::IOMemReader>(texture.encoded->data(), texture.encoded->size());
        void* proxy = reader.get();
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        name = embeddedTextureName(texture, 0);
    }
    auto input = OIIO::ImageInput::open(name, &config);
    if (!input) {
        const std::string reason = firstLine(OIIO::geterror());
        return "cannot read the texture: " + (reason.empty() ? std::string("not an image OpenImageIO reads") : reason);
    }
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        return "cannot read the texture: it has no pixels";
    const std::string claim = claimProblem(*input, textureFileBytes(texture));
    if (!claim.empty()) return "cannot read the texture: " + claim;
    const bool eightBit = spec.format == OIIO::TypeDesc::UINT8;
    const bool linear = spec.format.is_floating_point();
    const int channels = spec.nchannels;
    const std::size_t w = std::size_t(spec.width), h = std::size_t(spec.height);
    std::vector<float> pixels;
    const std::string failure = readPixelsGrowing(*input, pixels);
    if (!failure.empty()) return "cannot read the texture: " + failure;
    out = TextureImage{};
    out.width = spec.width;
    out.height = spec.height;
    if (eightBit) out.bytes.resize(4 * w * h);
    else out.floats.resize(4 * w * h);
    for (std::size_t y = 0; y < h; ++y) {
        const float* row = &pixels[(h - 1 - y) * w * std::size_t(channels)];  // OpenGL's rows run bottom first
        for (std::size_t x = 0; x < w; ++x) {
            const float* p = row + x * std::size_t(channels);
            // One or two channels: grey (and alpha) in all three, as the PNG path (texture_sampler.cpp) gives them.
            const float rgb[3] = {p[0], channels >= 3 ? p[1] : p[0], channels >= 3 ? p[2] : p[0]};
            for (int c = 0; c < 4; ++c) {
                float v = c < 3 ? rgb[c] : 1.0f;
                if (c < 3 && linear) v = srgbEncoded(v);
                const std::size_t at = 4 * (y * w + x) + std::size_t(c);
                // An 8-bit value read as float is n / 255 exactly enough to round back to n.
                if (eightBit) out.bytes[at] = std::uint8_t(std::lround(std::min(std::max(v, 0.0f), 1.0f) * 255.0f));
                else out.floats[at] = v;
            }
        }
    }
    return {};
}

}  // namespace celray
