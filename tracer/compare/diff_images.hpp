#pragma once
// The comparison's pictures.
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/image.hpp>

namespace celray {

// Identical pixels show the traced image dimmed to a quarter, so the scene stays recognisable;
// every other pixel is its class's colour (pixelClassInfo).
Image8 makeDiffImage(const Image8& trace, const std::vector<PixelClass>& classes);

// raster | trace | diff, left to right, on one row with a narrow dark gap between panels.
Image8 makeSideBySide(const Image8& raster, const Image8& trace, const Image8& diff);

}  // namespace celray
