#pragma once
// Text drawn into the comparison's pictures: the panel labels of side_by_side.png.
//
// A 5x7 bitmap font of its own, with just the lowercase letters those labels use: three fixed words
// do not justify a font library (FreeType plus a font file found at run time), and a picture that
// is a golden image must not change with the fonts a machine has installed.
#include <array>
#include <cstdint>
#include <string>

#include <celray/image.hpp>

namespace celray {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

// Pixels the text spans at this scale: each glyph and a one-column gap after all but the last.
int labelWidth(const std::string& text, int scale);

// Draws text with its top-left corner at (x, y) into an RGB image, each font pixel a scale x scale
// block, clipped to [clipX0, clipX1) and the image. Throws Error for a character the font lacks
// (a label someone adds must add its glyphs too).
void drawLabel(Image8& image, int x, int y, const std::string& text, int scale, const std::array<std::uint8_t, 3>& color,
               int clipX0, int clipX1);

}  // namespace celray
