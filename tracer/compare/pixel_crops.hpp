#pragma once
// Finding the pixels a user has to look at: their positions, and zoomed crops around them. A few red
// pixels in a dimmed diff image are invisible; report.json lists them and report.html shows each.
#include <cstddef>
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/image.hpp>

namespace celray {

struct PixelPosition {
    int x = 0, y = 0;  // y from the top, as in the images
};

// The pixels of class c in row order, at most limit of them.
std::vector<PixelPosition> pixelsOfClass(const PixelAnalysis& analysis, PixelClass c, std::size_t limit);

constexpr int kCropSize = 16;  // image pixels a side, the pixel itself at (8, 8)
constexpr int kCropZoom = 8;   // each shown as an 8x8 block: nearest neighbour, no blur to hide it

// The kCropSize x kCropSize block around (x, y) of an RGB image, scaled kCropZoom times; outside
// the image it is dark grey, and the pixel itself has a dashed black-and-white frame inside its
// block, visible on any colour.
Image8 zoomCrop(const Image8& image, int x, int y);

}  // namespace celray
