#include "tracer/compare/diff_images.hpp"

#include <algorithm>
#include <cstring>

#include "tracer/compare/label_font.hpp"

namespace celray {

namespace {
constexpr int kGap = 8;
constexpr std::uint8_t kGapGrey = 40;
constexpr std::array<std::uint8_t, 3> kLabelColor = {230, 230, 230};
}  // namespace

int labelScale(int panelWidth) { return std::max(2, panelWidth / 200); }

int labelStripHeight(int panelWidth) { return (kGlyphHeight + 4) * labelScale(panelWidth); }

Image8 makeDiffImage(const Image8& trace, const std::vector<PixelClass>& classes) {
    Image8 diff;
    diff.width = trace.width;
    diff.height = trace.height;
    diff.channels = 3;
    diff.pixels.resize(std::size_t(trace.width) * trace.height * 3);
    for (std::size_t i = 0; i < classes.size(); ++i) {
        std::uint8_t* out = &diff.pixels[i * 3];
        const std::uint8_t* in = &trace.pixels[i * std::size_t(trace.channels)];
        if (classes[i] == PixelClass::Identical) {
            for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(in[c] / 4);
        } else {
            const auto& color = pixelClassInfo(classes[i]).color;
            std::copy(color.begin(), color.end(), out);
        }
    }
    return diff;
}

Image8 makeSideBySide(const Image8& raster, const Image8& trace, const Image8& diff) {
    const Image8* panels[] = {&raster, &trace, &diff};
    const char* labels[] = {"raster", "trace", "difference"};
    const int strip = labelStripHeight(trace.width), scale = labelScale(trace.width);
    Image8 out;
    out.width = 3 * trace.width + 2 * kGap;
    out.height = strip + trace.height;
    out.channels = 3;
    out.pixels.assign(std::size_t(out.width) * out.height * 3, kGapGrey);
    for (int p = 0; p < 3; ++p) {
        const Image8& panel = *panels[p];
        const int x0 = p * (trace.width + kGap);
        for (int y = 0; y < panel.height && strip + y < out.height; ++y)
            for (int x = 0; x < panel.width && x0 + x < out.width; ++x)
                std::memcpy(out.at(x0 + x, strip + y), panel.at(x, y), 3);
        // Centred over its panel, clipped to it where the panel is narrower than the word.
        const int textX = x0 + std::max(0, (trace.width - labelWidth(labels[p], scale)) / 2);
        const int textY = (strip - kGlyphHeight * scale) / 2;
        drawLabel(out, textX, textY, labels[p], scale, kLabelColor, x0, x0 + trace.width);
    }
    return out;
}

}  // namespace celray
