#include "toon/image/texture_pyramid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace celray {

namespace {

constexpr float kByte = 1.0f / 255.0f;

// A texel index of one axis wrapped into [0, size) by OpenGL's rule for the mode (GL 3.3 core,
// table 3.19; MIRRORED_REPEAT: (size - 1) - mirror((i mod 2 size) - size)).
inline int wrapIndex(int i, int size, TextureWrap wrap) {
    if (unsigned(i) < unsigned(size)) return i;  // inside the image: every mode leaves it (and no division)
    if (wrap == TextureWrap::Clamp) return i < 0 ? 0 : (i >= size ? size - 1 : i);
    if (wrap == TextureWrap::Mirror) {
        const int period = 2 * size;
        int m = i % period;
        if (m < 0) m += period;
        return m < size ? m : period - 1 - m;
    }
    const int m = i % size;
    return m < 0 ? m + size : m;
}

// Where a texture coordinate falls between texel centres of an axis of `size` texels: the lower
// texel and the upper one's weight. A coordinate beyond +-1e7 texels is held there (a float that
// large has no fraction left, and the index must stay an int); NaN goes there too.
inline void texelSpan(float coordinate, int size, int& lower, float& weight) {
    float x = coordinate * float(size) - 0.5f;
    if (!(x > -1.0e7f)) x = -1.0e7f;
    if (x > 1.0e7f) x = 1.0e7f;
    const float f = std::floor(x);
    lower = int(f);
    weight = x - f;
}

// log2 of a footprint side in texels of level 0, as OpenGL's level of detail, from the side's
// square (half its log2: no square root): 0 for magnification (and NaN), at most the coarsest level.
inline float levelOfDetail(float sideSquared, int coarsest) {
    float lod = sideSquared > 0.0f ? 0.5f * std::log2(sideSquared) : 0.0f;
    if (!(lod > 0.0f)) lod = 0.0f;
    return std::min(lod, float(coarsest));
}

}  // namespace

TexturePyramid::TexturePyramid(TextureImage image) {
    eightBit_ = !image.bytes.empty();
    Level base;
    base.width = std::max(image.width, 1);
    base.height = std::max(image.height, 1);
    base.bytes = std::move(image.bytes);
    base.floats = std::move(image.floats);
    levels_.push_back(std::move(base));
    while (levels_.back().width > 1 || levels_.back().height > 1) {
        const Level& from = levels_.back();
        Level to;
        to.width = std::max(1, from.width / 2);
        to.height = std::max(1, from.height / 2);
        const std::size_t texels = std::size_t(to.width) * std::size_t(to.height);
        if (eightBit_) to.bytes.resize(4 * texels);
        else to.floats.resize(4 * texels);
        const float scaleX = float(from.width) / float(to.width), scaleY = float(from.height) / float(to.height);
        auto value = [&](int x, int y, int c) {
            const std::size_t at = 4 * (std::size_t(y) * std::size_t(from.width) + std::size_t(x)) + std::size_t(c);
            return eightBit_ ? float(from.bytes[at]) : from.floats[at];
        };
        // Rows in parallel: each texel is a function of the level above alone, so the result is
        // the same for any thread count.
        tbb::parallel_for(tbb::blocked_range<int>(0, to.height, 8), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y < rows.end(); ++y) {
                // The texel's centre in the level above (at least 0.5 texels in: no clamp below).
                const float sy = (float(y) + 0.5f) * scaleY - 0.5f;
                const int y0 = int(std::floor(sy)), y1 = std::min(y0 + 1, from.height - 1);
                const float wy = sy - float(y0);
                for (int x = 0; x < to.width; ++x) {
                    const float sx = (float(x) + 0.5f) * scaleX - 0.5f;
                    const int x0 = int(std::floor(sx)), x1 = std::min(x0 + 1, from.width - 1);
                    const float wx = sx - float(x0);
                    const std::size_t at = 4 * (std::size_t(y) * std::size_t(to.width) + std::size_t(x));
                    for (int c = 0; c < 4; ++c) {
                        const float bottom = value(x0, y0, c) * (1.0f - wx) + value(x1, y0, c) * wx;
                        const float top = value(x0, y1, c) * (1.0f - wx) + value(x1, y1, c) * wx;
                        const float v = bottom * (1.0f - wy) + top * wy;
                        if (eightBit_) to.bytes[at + std::size_t(c)] = std::uint8_t(std::lround(std::min(std::max(v, 0.0f), 255.0f)));
                        else to.floats[at + std::size_t(c)] = v;
                    }
                }
            }
        });
        levels_.push_back(std::move(to));
    }
}

glm::vec3 TexturePyramid::texel(int level, int x, int y) const {
    const Level& l = levels_[std::size_t(level)];
    const std::size_t at = 4 * (std::size_t(y) * std::size_t(l.width) + std::size_t(x));
    if (eightBit_) return glm::vec3(l.bytes[at], l.bytes[at + 1], l.bytes[at + 2]) * kByte;
    return glm::vec3(l.floats[at], l.floats[at + 1], l.floats[at + 2]);
}

glm::vec3 TexturePyramid::bilinear(int level, glm::vec2 uv, TextureWrap wrapS, TextureWrap wrapT) const {
    const Level& l = levels_[std::size_t(level)];
    int x0 = 0, y0 = 0;
    float wx = 0.0f, wy = 0.0f;
    texelSpan(uv.x, l.width, x0, wx);
    texelSpan(uv.y, l.height, y0, wy);
    const std::size_t xa = std::size_t(wrapIndex(x0, l.width, wrapS)), xb = std::size_t(wrapIndex(x0 + 1, l.width, wrapS));
    const std::size_t rowA = std::size_t(wrapIndex(y0, l.height, wrapT)) * std::size_t(l.width);
    const std::size_t rowB = std::size_t(wrapIndex(y0 + 1, l.height, wrapT)) * std::size_t(l.width);
    const std::size_t at[4] = {4 * (rowA + xa), 4 * (rowA + xb), 4 * (rowB + xa), 4 * (rowB + xb)};
    const float w[4] = {(1.0f - wx) * (1.0f - wy), wx * (1.0f - wy), (1.0f - wx) * wy, wx * wy};
    glm::vec3 sum(0.0f);
    if (eightBit_) {
        for (int k = 0; k < 4; ++k) {
            const std::uint8_t* p = &l.bytes[at[k]];
            sum += w[k] * glm::vec3(float(p[0]), float(p[1]), float(p[2]));
        }
        return sum * kByte;
    }
    for (int k = 0; k < 4; ++k) {
        const float* p = &l.floats[at[k]];
        sum += w[k] * glm::vec3(p[0], p[1], p[2]);
    }
    return sum;
}

glm::vec3 TexturePyramid::atLevelOfDetail(glm::vec2 uv, float lod, const TextureLookup& lookup) const {
    const int level = int(std::floor(lod));
    const float blend = lod - float(level);
    glm::vec3 colour = bilinear(level, uv, lookup.wrapS, lookup.wrapT);
    if (blend > 0.0f && level + 1 < levels())
        colour = colour * (1.0f - blend) + bilinear(level + 1, uv, lookup.wrapS, lookup.wrapT) * blend;
    return colour;
}

glm::vec3 TexturePyramid::sample(const TextureFootprint& f, const TextureLookup& lookup) const {
    const glm::vec2 texels(float(levels_[0].width), float(levels_[0].height));
    const glm::vec2 dx = f.dx * texels, dy = f.dy * texels;
    const float squareX = glm::dot(dx, dx), squareY = glm::dot(dy, dy);
    const float longSquare = std::max(squareX, squareY);
    const int coarsest = levels() - 1;
    // Anisotropic only where the footprint covers more than a texel (magnification is bilinear).
    if (lookup.filter == TextureFilter::Anisotropic && lookup.maxAnisotropy > 1 && longSquare > 1.0f) {
        const float longSide = std::sqrt(longSquare), shortSide = std::sqrt(std::min(squareX, squareY));
        const float ratio = shortSide > 0.0f ? longSide / shortSide : float(lookup.maxAnisotropy);
        const int n = ratio < float(lookup.maxAnisotropy) ? std::max(1, int(std::ceil(ratio))) : lookup.maxAnisotropy;
        if (n > 1) {
            const glm::vec2 axis = squareX >= squareY ? f.dx : f.dy;
            const float side = longSide / float(n);
            const float lod = levelOfDetail(side * side, coarsest);
            glm::vec3 sum(0.0f);
            // EXT_texture_filter_anisotropic: samples at x - 1/2 + i / (N + 1), i = 1..N.
            for (int i = 1; i <= n; ++i)
                sum += atLevelOfDetail(f.uv + axis * (float(i) / float(n + 1) - 0.5f), lod, lookup);
            return sum / float(n);
        }
    }
    return atLevelOfDetail(f.uv, levelOfDetail(longSquare, coarsest), lookup);
}

}  // namespace celray
