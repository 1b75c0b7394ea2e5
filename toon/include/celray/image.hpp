#pragma once
// Images as celray hands them over: linear float RGBA (what a render produces, alpha = coverage),
// and 8-bit images as an RGBA8 framebuffer holds them. Rows are stored top row first, as image files
// hold them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/plane_allocator.hpp>

namespace celray {

// A render writes every pixel of its frame: its plane is not zeroed first (that was a serial pass
// over 33 MB at 1080p before any tile ran) and reuses the pages of the last frame freed
// (plane_allocator.hpp). Image(w, h) and every copy still give defined values.
using ColorPlane = std::vector<glm::vec4, PlaneAllocator<glm::vec4>>;

struct Image {
    int width = 0;
    int height = 0;
    ColorPlane color;  // linear, unclamped; width * height, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), color(std::size_t(w) * std::size_t(h), glm::vec4(0.0f)) {}

    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    const glm::vec4& at(int x, int y) const { return color[index(x, y)]; }
    glm::vec4& at(int x, int y) { return color[index(x, y)]; }
};

// An 8-bit image, `channels` values per pixel, top row first.
struct Image8 {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> pixels;

    std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

// Clamps and rounds linear colour exactly as glReadPixels of an RGBA8 target does (no gamma).
Image8 toImage8(const Image& image, int channels = 3);

// The reverse, for 8-bit images (a raster frame, a file): value / 255, alpha 1 when there is none.
Image toImage(const Image8& image);

}  // namespace celray
