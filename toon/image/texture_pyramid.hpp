#pragma once
// A texture's MIP pyramid, held by celray and sampled by it, for the traced image. Level 0 is the
// image as TextureImage gives it (what the raster version uploads); each further level is made by
// the rule Mesa's glGenerateMipmap follows (half the size, rounded down, at least 1; each texel the
// bilinear value of the level above at its centre, so a 2x2 box average where the size halves
// exactly), stored in the image's own type (8 bits a channel, or float), as OpenGL stores it.
// The sampling follows OpenGL's rules too (GL 3.3 core 3.8.11, EXT_texture_filter_anisotropic), so
// both back ends agree: see sample(). Private to toon/image and its callers.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/material.hpp>
#include "toon/image/texture_sampler.hpp"

namespace celray {

// How one texture is looked up (TextureRef's settings).
struct TextureLookup {
    TextureWrap wrapS = TextureWrap::Repeat, wrapT = TextureWrap::Repeat;
    TextureFilter filter = TextureFilter::Trilinear;
    int maxAnisotropy = 16;
};

class TexturePyramid {
public:
    explicit TexturePyramid(TextureImage image);

    int levels() const { return int(levels_.size()); }
    int width(int level) const { return levels_[std::size_t(level)].width; }
    int height(int level) const { return levels_[std::size_t(level)].height; }
    // Texel (x, y) of a level (y = 0 the bottom row), as display values in [0, 1] for 8 bits.
    glm::vec3 texel(int level, int x, int y) const;

    // The colour over a pixel's footprint. Trilinear: the level of detail is log2 of the longer of
    // the footprint's two sides in texels of level 0; at or below 0 level 0 alone, bilinearly
    // (magnification), else the two levels around it, each bilinear, blended by its fraction.
    // Anisotropic: N = min(ceil(long side / short side), maxAnisotropy) trilinear samples at the
    // level of detail log2(long side / N), spread evenly along the long side, averaged.
    // A function of its arguments only (no state): the same on every thread.
    glm::vec3 sample(const TextureFootprint& footprint, const TextureLookup& lookup) const;

    // One level's bilinear lookup at a texture coordinate (u, v; v up), with the wrap modes.
    glm::vec3 bilinear(int level, glm::vec2 uv, TextureWrap wrapS, TextureWrap wrapT) const;

private:
    struct Level {
        int width = 0, height = 0;
        std::vector<std::uint8_t> bytes;  // RGBA, rows bottom first, when the image is 8-bit
        std::vector<float> floats;        // RGBA otherwise
    };
    glm::vec3 atLevelOfDetail(glm::vec2 uv, float lod, const TextureLookup& lookup) const;
    std::vector<Level> levels_;
    bool eightBit_ = true;
};

}  // namespace celray
