#include "tracer/compare/pixel_crops.hpp"

#include <algorithm>

namespace celray {

namespace {
constexpr std::uint8_t kOutsideGrey = 40;
}  // namespace

std::vector<PixelPosition> pixelsOfClass(const PixelAnalysis& analysis, PixelClass c, std::size_t limit) {
    std::vector<PixelPosition> out;
    const int width = analysis.metrics.width;
    for (std::size_t i = 0; i < analysis.classes.size() && out.size() < limit; ++i)
        if (analysis.classes[i] == c) out.push_back({int(i % std::size_t(width)), int(i / std::size_t(width))});
    return out;
}

Image8 zoomCrop(const Image8& image, int x, int y) {
    constexpr int side = kCropSize * kCropZoom;
    Image8 crop;
    crop.width = crop.height = side;
    crop.channels = 3;
    crop.pixels.assign(std::size_t(side) * side * 3, kOutsideGrey);
    const int x0 = x - kCropSize / 2, y0 = y - kCropSize / 2;
    for (int cy = 0; cy < side; ++cy)
        for (int cx = 0; cx < side; ++cx) {
            const int sx = x0 + cx / kCropZoom, sy = y0 + cy / kCropZoom;
            if (sx < 0 || sy < 0 || sx >= image.width || sy >= image.height) continue;
            std::copy_n(image.at(sx, sy), 3, crop.at(cx, cy));
        }
    // The frame: the outermost ring of the pixel's own block, dashed in two-pixel steps.
    const int b0 = (kCropSize / 2) * kCropZoom, b1 = b0 + kCropZoom - 1;
    for (int cy = b0; cy <= b1; ++cy)
        for (int cx = b0; cx <= b1; ++cx) {
            if (cx != b0 && cx != b1 && cy != b0 && cy != b1) continue;
            const std::uint8_t v = ((cx + cy) / 2) % 2 ? 255 : 0;
            std::fill_n(crop.at(cx, cy), 3, v);
        }
    return crop;
}

}  // namespace celray
