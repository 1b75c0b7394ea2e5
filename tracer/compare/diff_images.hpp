#pragma once
// The comparison's pictures.
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/image.hpp>

namespace celray {

// Identical pixels show the traced image dimmed to a quarter, so the scene stays recognisable;
// every other pixel is its class's colour (pixelClassInfo).
Image8 makeDiffImage(const Image8& trace, const std::vector<PixelClass>& classes);

// Above the panels of side_by_side.png: a dark strip with each panel's name ("raster", "trace",
// "difference"), so the picture says what it shows wherever it is looked at (the README, a chat).
// The 5x7 glyphs are drawn 2x on small panels and larger on wide ones, so that the compare README's picture,
// shown at about a quarter of its width, still reads (1280-pixel panels: 6x, a 66-pixel strip).
int labelScale(int panelWidth);
int labelStripHeight(int panelWidth);

// raster | trace | diff, left to right, on one row with a narrow dark gap between panels, under a
// label strip.
Image8 makeSideBySide(const Image8& raster, const Image8& trace, const Image8& diff);

}  // namespace celray
