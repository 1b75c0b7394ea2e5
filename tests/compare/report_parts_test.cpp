// The report's parts on hand-made inputs: shares that never round to all or none, the labels of
// side_by_side.png, the list and zoomed crops of the unexplained pixels, and the line widths.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/compare/pixel_analysis_case.hpp"
#include "tracer/compare/compare_report.hpp"
#include "tracer/compare/diff_images.hpp"
#include "tracer/compare/line_width_plot.hpp"
#include "tracer/compare/line_widths.hpp"
#include "tracer/compare/label_font.hpp"
#include "tracer/compare/percent.hpp"
#include "tracer/compare/pixel_analysis.hpp"
#include "tracer/compare/pixel_crops.hpp"
#include <celray/error.hpp>

using namespace celray;

using Case = celray::testing::Case;  // both images grey on one surface: tests then change single pixels

TEST(PixelAnalysisReport, SharesNeverRoundToAllOrNone) {
    // A hand-made 1280x720 result: one pixel outside 1/255, one pixel not identical... of 921600.
    CompareMetrics m;
    m.pixels = 1280 * 720;
    m.withinOneLevel = m.pixels - 1;
    m.identical = 1;
    EXPECT_EQ(percentOf(m.withinOneLevel, m.pixels, 3), "> 99.999 %");  // 99.99989 would print 100.000
    EXPECT_EQ(percentOf(m.identical, m.pixels, 3), "< 0.001 %");
    EXPECT_EQ(percentOf(m.pixels, m.pixels, 3), "100.000 %");
    EXPECT_EQ(percentOf(0, m.pixels, 3), "0.000 %");
    EXPECT_EQ(percentOf(m.pixels - 100, m.pixels, 3), "99.989 %");  // where rounding is honest it stays
    EXPECT_EQ(percentOf(m.pixels - 1, m.pixels, 4), "99.9999 %");
    EXPECT_EQ(percentOf(1, 2, 4), "50.0000 %");
    EXPECT_EQ(percentOf(0, 0, 3), "-");
}

TEST(PixelAnalysisReport, SideBySideNamesEachPanelAboveIt) {
    Case c(130, 4);  // panels wider than "difference" (10 glyphs of 12 px, less the last gap)
    const Image8 diff = makeDiffImage(c.trace, c.run().classes);
    const Image8 side = makeSideBySide(c.raster, c.trace, diff);
    const int strip = labelStripHeight(c.width), scale = labelScale(c.width);
    EXPECT_EQ(scale, 2);
    EXPECT_EQ(labelScale(1280), 6);
    ASSERT_EQ(side.height, strip + 4);
    // Text pixels (light on the dark strip) in each panel's part of the strip, as many as its word has.
    auto textPixels = [&](int panel) {
        int n = 0;
        const int gap = (side.width - 3 * c.width) / 2;
        const int x0 = panel * (c.width + gap);
        for (int y = 0; y < strip; ++y)
            for (int x = x0; x < x0 + c.width; ++x) n += side.at(x, y)[0] > 200;
        return n;
    };
    auto wordPixels = [&](const std::string& word) {
        Image8 image;
        image.width = labelWidth(word, scale);
        image.height = kGlyphHeight * scale;
        image.channels = 3;
        image.pixels.assign(std::size_t(image.width) * image.height * 3, 0);
        drawLabel(image, 0, 0, word, scale, {255, 255, 255}, 0, image.width);
        int n = 0;
        for (std::size_t i = 0; i < image.pixels.size(); i += 3) n += image.pixels[i] == 255;
        return n;
    };
    EXPECT_EQ(textPixels(0), wordPixels("raster"));
    EXPECT_EQ(textPixels(1), wordPixels("trace"));
    EXPECT_EQ(textPixels(2), wordPixels("difference"));
    EXPECT_GT(wordPixels("difference"), wordPixels("trace"));
    EXPECT_EQ(labelWidth("trace", 2), 5 * 12 - 2);
    Image8 small = side;
    EXPECT_THROW(drawLabel(small, 0, 0, "RASTER", 2, {255, 255, 255}, 0, small.width), Error);  // no such glyphs
}

TEST(PixelAnalysisReport, UnexplainedPixelsAreListedInRowOrderWithCrops) {
    Case c(20, 10);
    c.setRaster(15, 2, 0);
    c.setRaster(3, 7, 0);
    c.setRaster(4, 2, 0);
    const PixelAnalysis a = c.run();
    const std::vector<PixelPosition> all = pixelsOfClass(a, PixelClass::Unexplained, 1000);
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].x, 4);
    EXPECT_EQ(all[0].y, 2);
    EXPECT_EQ(all[1].x, 15);
    EXPECT_EQ(all[2].y, 7);
    EXPECT_EQ(pixelsOfClass(a, PixelClass::Unexplained, 2).size(), 2u);

    // The crop of (3, 7): 16x16 pixels around it, each an 8x8 block, nearest neighbour.
    c.setRaster(2, 7, 77);
    const Image8 crop = zoomCrop(c.raster, 3, 7);
    ASSERT_EQ(crop.width, kCropSize * kCropZoom);
    ASSERT_EQ(crop.height, kCropSize * kCropZoom);
    const int centre = (kCropSize / 2) * kCropZoom;
    EXPECT_EQ(crop.at(centre + 3, centre + 3)[0], 0);                 // the pixel, inside its frame
    for (int dy = 0; dy < kCropZoom; ++dy)
        for (int dx = 0; dx < kCropZoom; ++dx) EXPECT_EQ(crop.at(centre - kCropZoom + dx, centre + dy)[0], 77);  // its left neighbour
    EXPECT_EQ(crop.at(centre + kCropZoom, centre)[0], 128);           // the right one
    EXPECT_EQ(crop.at(0, 0)[0], 40);                                  // (-5, -1): outside the image
    EXPECT_EQ(crop.at(centre, kCropSize * kCropZoom - 1)[0], 40);     // row 14 of 10
    // The frame is black and white, around the pixel's block only.
    bool black = false, white = false;
    for (int x = centre; x < centre + kCropZoom; ++x) {
        black |= crop.at(x, centre)[0] == 0;
        white |= crop.at(x, centre)[0] == 255;
    }
    EXPECT_TRUE(black && white);
}

namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; p += what.size()) ++n;
    return n;
}

}  // namespace

TEST(PixelAnalysisReport, LineWidthsAreInTheJsonAndPlottedInTheHtml) {
    CompareResult result;
    result.analysis = Case(4, 4).run();
    std::vector<float> outline;
    for (int i = 0; i < 100; ++i) outline.push_back(1.5f + 0.01f * i);  // 1.5 to 2.49
    result.lineWidths[1] = summarizeLineWidths(outline, 7);
    result.lineWidths[0] = summarizeLineWidths({3.0f, 4.0f, 5.0f}, 0);

    const nlohmann::json json = nlohmann::json::parse(reportJson(result));
    const nlohmann::json& widths = json["lineWidths"];
    EXPECT_EQ(widths.size(), 5u);
    EXPECT_EQ(widths["outline"]["count"].get<int>(), 100);
    EXPECT_EQ(widths["outline"]["rejected"].get<int>(), 7);
    EXPECT_NEAR(widths["outline"]["median"].get<double>(), 1.995, 1e-5);
    EXPECT_NEAR(widths["outline"]["p5"].get<double>(), 1.5495, 1e-5);
    EXPECT_NEAR(widths["outline"]["p95"].get<double>(), 2.4405, 1e-5);
    EXPECT_DOUBLE_EQ(widths["silhouette"]["median"].get<double>(), 4.0);
    for (const char* none : {"crease", "depth", "material"}) {
        EXPECT_EQ(widths[none]["count"].get<int>(), 0) << none;
        EXPECT_EQ(widths[none]["median"].get<double>(), 0.0) << none;
    }

    const std::string html = reportHtml(result, {});
    EXPECT_EQ(occurrences(html, "<svg"), 5u);  // a plot for every series, the empty ones say so
    EXPECT_EQ(occurrences(html, "no line of this kind"), 3u);
    EXPECT_NE(html.find("median 2.00 px, p5 1.55, p95 2.44"), std::string::npos);
    EXPECT_NE(html.find("median 4.00 px, p5 3.10, p95 4.90"), std::string::npos);
    EXPECT_EQ(html.find("http"), std::string::npos) << "the page loads nothing, the SVG needs no namespace URL";
}

TEST(PixelAnalysisReport, TheHistogramsBarsAddUpToTheSamples) {
    // Widths 2.0 (x3) and 2.6 (x1): two bars of a quarter pixel, one three times the other's height.
    const std::string svg = lineWidthHistogramSvg("crease", summarizeLineWidths({2.0f, 2.0f, 2.0f, 2.6f}, 0));
    EXPECT_EQ(occurrences(svg, "fill=\"#6b8fc7\""), 2u);
    EXPECT_NE(svg.find(">crease<"), std::string::npos);
    EXPECT_NE(svg.find("4 samples"), std::string::npos);
    EXPECT_EQ(occurrences(svg, "stroke=\"#c62828\""), 3u);  // p5, median, p95
}
