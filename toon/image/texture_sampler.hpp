#pragma once
// Diffuse textures for both back ends, behind an interface that names no OpenImageIO type (all of
// that stays in texture_sampler.cpp and texture_image.cpp, so it can move into a module of its own).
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

// The textures of one render, sampled through OpenImageIO's TextureSystem (cached, a MIP pyramid
// built in memory, any format it reads), trilinear by OpenGL's rule (texture_sampler.cpp). Its
// own TextureSystem, not the process's shared one, so renders do not see each other's state. sample() is thread-safe and a
// function of its arguments only: the same footprint gives the same colour on any thread.
class TextureSampler {
public:
    TextureSampler();
    ~TextureSampler();
    TextureSampler(const TextureSampler&) = delete;
    TextureSampler& operator=(const TextureSampler&) = delete;

    // Opens the texture and returns its index; the same file with the same wrap modes gives the
    // same index. Throws Error "FILE: cannot read the texture: REASON" when it cannot be read.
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

// Throws Error as TextureSampler::add does.
TextureImage readTextureImage(const TextureRef& texture);

}  // namespace celray
