#pragma once
// What the texture readers (texture_sampler.cpp outside the image module, oiio_texture_*.cpp inside
// it) share about where a texture's bytes come from. Header-only, so the module links no celray code.
// Private to toon/image.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include <celray/material.hpp>

namespace celray {

// Throws Error "PATH: cannot read the texture: REASON" unless PATH is a readable regular file.
void checkTextureFile(const std::string& path);

// OpenImageIO's message up to its first line break (it may add a second line repeating the first).
inline std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

// A name for an embedded image (TextureRef::encoded) that no file has, ending in the extension of
// the format its bytes start with (".png", ".jpg"...; none when unknown).
inline std::string embeddedTextureName(const TextureRef& texture, std::size_t serial) {
    const std::vector<unsigned char>& b = *texture.encoded;
    auto startsWith = [&](std::initializer_list<unsigned char> magic) {
        return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
    };
    std::string extension;
    if (startsWith({0x89, 'P', 'N', 'G'})) extension = ".png";
    else if (startsWith({0xFF, 0xD8, 0xFF})) extension = ".jpg";
    else if (startsWith({'R', 'I', 'F', 'F'})) extension = ".webp";
    else if (startsWith({'B', 'M'})) extension = ".bmp";
    return "embedded:" + std::to_string(serial) + ":" + texture.path + extension;
}

// The sRGB transfer function (linear light -> display value), negative values and NaN as 0.
inline float srgbEncoded(float linear) {
    if (!(linear > 0.0f)) return 0.0f;
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace celray
