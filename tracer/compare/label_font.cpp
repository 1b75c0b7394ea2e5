#include "tracer/compare/label_font.hpp"

#include <algorithm>

#include <celray/error.hpp>

namespace celray {

namespace {

struct Glyph {
    char c;
    std::uint8_t rows[kGlyphHeight];  // top row first; bit 4 is the leftmost column
};

// The letters of "raster", "trace" and "difference", after the classic 5x7 terminal shapes.
constexpr Glyph kGlyphs[] = {
    {'a', {0b00000, 0b00000, 0b01110, 0b00001, 0b01111, 0b10001, 0b01111}},
    {'c', {0b00000, 0b00000, 0b01110, 0b10000, 0b10000, 0b10001, 0b01110}},
    {'d', {0b00001, 0b00001, 0b01101, 0b10011, 0b10001, 0b10001, 0b01111}},
    {'e', {0b00000, 0b00000, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110}},
    {'f', {0b00110, 0b01001, 0b01000, 0b11100, 0b01000, 0b01000, 0b01000}},
    {'i', {0b00100, 0b00000, 0b01100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'n', {0b00000, 0b00000, 0b10110, 0b11001, 0b10001, 0b10001, 0b10001}},
    {'r', {0b00000, 0b00000, 0b10110, 0b11001, 0b10000, 0b10000, 0b10000}},
    {'s', {0b00000, 0b00000, 0b01111, 0b10000, 0b01110, 0b00001, 0b11110}},
    {'t', {0b01000, 0b01000, 0b11100, 0b01000, 0b01000, 0b01001, 0b00110}},
};

const Glyph& glyphOf(char c) {
    for (const Glyph& g : kGlyphs)
        if (g.c == c) return g;
    throw Error(std::string("label font: no glyph for '") + c + "'");
}

}  // namespace

int labelWidth(const std::string& text, int scale) {
    return text.empty() ? 0 : int(text.size()) * (kGlyphWidth + 1) * scale - scale;
}

void drawLabel(Image8& image, int x, int y, const std::string& text, int scale, const std::array<std::uint8_t, 3>& color,
               int clipX0, int clipX1) {
    clipX0 = std::max(clipX0, 0);
    clipX1 = std::min(clipX1, image.width);
    for (std::size_t k = 0; k < text.size(); ++k) {
        const Glyph& glyph = glyphOf(text[k]);
        const int gx = x + int(k) * (kGlyphWidth + 1) * scale;
        for (int row = 0; row < kGlyphHeight; ++row)
            for (int col = 0; col < kGlyphWidth; ++col) {
                if (!(glyph.rows[row] & (1u << (kGlyphWidth - 1 - col)))) continue;
                for (int sy = 0; sy < scale; ++sy)
                    for (int sx = 0; sx < scale; ++sx) {
                        const int px = gx + col * scale + sx, py = y + row * scale + sy;
                        if (px < clipX0 || px >= clipX1 || py < 0 || py >= image.height) continue;
                        std::uint8_t* p = image.at(px, py);
                        for (int c = 0; c < 3; ++c) p[c] = color[c];
                    }
            }
    }
}

}  // namespace celray
