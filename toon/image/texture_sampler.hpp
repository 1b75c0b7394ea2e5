#pragma once
// Diffuse textures for both back ends, behind an interface that names no OpenImageIO type: an 8-bit
// PNG (the common case) is decoded by libspng, any other format by the image module
// (oiio_texture_image.cpp), so a render with PNG textures never loads OpenImageIO.
//
// Texture coordinates are a mesh's (u, v with v up, as OBJ and OpenGL count them); u = 0 is the
// image's left column, v = 0 its bottom row. Colours come back as display values, the values
// celray's raw framebuffer writes (scenes/README.md, "Textures"): an integer image (8- or 16-bit
// PNG, JPEG, TIFF...) as it is stored, a floating-point image (EXR, HDR, float TIFF: linear light
// by convention) encoded with the sRGB transfer function, so a textured model looks like its
// texture whatever the format.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>

namespace celray {

// Where one sample looks: the texture coordinate and its change for one pixel to the right (dx)
// and one pixel up the image (dy): the pixel's footprint in texture space.
struct TextureFootprint {
    glm::vec2 uv{0.0f};
    glm::vec2 dx{0.0f}, dy{0.0f};
};

// The sRGB transfer function (linear light -> display value), negative values as 0.
float encodeSrgb(float linear);

// The textures of one render, each a MIP pyramid celray holds (texture_pyramid.hpp: the file read
// as readTextureImage reads it for the raster version, the levels made by OpenGL's rule) and
// samples by OpenGL's trilinear rule, or anisotropically where the texture asks for it. sample()
// is thread-safe and a function of its arguments only: the same footprint gives the same colour
// on any thread.
class TextureSampler {
public:
    TextureSampler();
    ~TextureSampler();
    TextureSampler(const TextureSampler&) = delete;
    TextureSampler& operator=(const TextureSampler&) = delete;

    // Reads the texture and returns its index; the same file with the same wrap modes and filter
    // gives the same index (and a file is read once whatever its settings). Throws Error
    // "FILE: cannot read the texture: REASON" when it cannot be read. Not concurrent with sample().
    int add(const TextureRef& texture);
    glm::vec3 sample(int texture, const TextureFootprint& footprint) const;
    std::size_t size() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

// A texture's pixels for an upload (the raster version): RGBA, rows bottom first (OpenGL's order),
// display values as TextureSampler gives them: 8 bits a channel for an 8-bit image, floats (already
// sRGB-encoded) for anything else.
struct TextureImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> bytes;  // 4 * width * height when the image is 8-bit
    std::vector<float> floats;        // 4 * width * height otherwise
};

// Throws Error as TextureSampler::add does. A PNG of at most 8 bits a channel through libspng,
// anything else (16-bit PNG included: its precision is kept as floats) through the image module.
TextureImage readTextureImage(const TextureRef& texture);

}  // namespace celray
