#pragma once
// What the texture readers (texture_sampler.cpp outside the image module, oiio_texture_*.cpp inside
// it) share about where a texture's bytes come from. Header-only, so the module links no celray code.
// Private to toon/image.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <celray/material.hpp>

namespace celray {

// Throws Error "PATH: cannot read the texture: REASON" unless PATH is a readable regular file.
void checkTextureFile(const std::string& path);

// OpenImageIO's message up to its first line break (it may add a second line repeating the first).
inline std::string firstLine(const std::string& message) { return message.substr(0, message.find('\n')); }

// The first line of OpenImageIO's message that says more than `name` (the cache's messages may
// start with a line holding the file's name alone).
inline std::string reasonLine(const std::string& message, const std::string& name) {
    std::size_t start = 0;
    while (start < message.size()) {
        const std::size_t end = std::min(message.find('\n', start), message.size());
        std::string line = message.substr(start, end - start);
        const std::size_t first = line.find_first_not_of(" \t");
        line = first == std::string::npos ? std::string() : line.substr(first);
        if (!line.empty() && line != name) return line;
        start = end + 1;
    }
    return {};
}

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

// The bytes a texture's image is decoded from: the embedded image's, or the file's size.
inline std::uint64_t textureFileBytes(const TextureRef& texture) {
    if (texture.encoded) return texture.encoded->size();
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(texture.path, ec);
    return ec ? 0 : std::uint64_t(size);
}

// The sRGB transfer function (linear light -> display value), negative values and NaN as 0.
inline float srgbEncoded(float linear) {
    if (!(linear > 0.0f)) return 0.0f;
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

}  // namespace celray
