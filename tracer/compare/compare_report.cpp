#include "tracer/compare/compare_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "toon/image/png_bytes.hpp"
#include "tracer/compare/base64.hpp"
#include "tracer/compare/line_width_plot.hpp"
#include "tracer/compare/line_widths.hpp"
#include "tracer/compare/percent.hpp"
#include "tracer/compare/pixel_analysis.hpp"
#include "tracer/compare/pixel_crops.hpp"

namespace celray {

namespace {

using nlohmann::json;

// report.json lists this many unexplained pixels (a broken shader makes them all unexplained: the
// list is to find a few, not to copy the image); report.html shows this many with crops.
constexpr std::size_t kListedPixels = 1000;
constexpr std::size_t kCroppedPixels = 24;

// preset and lighting, then the seed's numbers under their keys (the table in celray/toon_preset.hpp).
json toonJson(const ToonPreset& toon) {
    json out = {{"preset", toon.name}, {"lighting", lightingModeName(toon.lighting)}};
    for (const Field<ToonPreset>& f : kToonPresetFields)
        if (f.number) out[f.key] = toon.*f.number;
    return out;
}

std::string escapeHtml(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string format(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

std::string percent(std::size_t n, std::size_t total) { return escapeHtml(percentOf(n, total, 4)); }

std::string countAndPercent(std::size_t n, std::size_t total) { return std::to_string(n) + " (" + percent(n, total) + ")"; }

std::string hexColor(const std::array<std::uint8_t, 3>& c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c[0], c[1], c[2]);
    return buffer;
}

std::string rgb(const Image8& image, const PixelPosition& p) {
    const std::uint8_t* v = image.at(p.x, p.y);
    return std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " + std::to_string(v[2]);
}

std::string cropImage(const Image8& image, const PixelPosition& p, const char* what) {
    constexpr int side = kCropSize * kCropZoom;
    return "<img class=\"crop\" alt=\"" + std::string(what) + " around " + std::to_string(p.x) + ", " + std::to_string(p.y) +
           "\" width=\"" + std::to_string(side) + "\" height=\"" + std::to_string(side) + "\" src=\"data:image/png;base64," +
           base64Encode(encodePng(zoomCrop(image, p.x, p.y))) + "\">";
}

// Where the unexplained pixels are: a few red pixels in a dimmed diff image cannot be found by eye.
void unexplainedSection(std::ostringstream& h, const CompareResult& result) {
    const std::size_t count = result.analysis.metrics.unexplained();
    h << "<h2 id=\"unexplained\">Unexplained pixels</h2>\n";
    if (count == 0) {
        h << "<p>None.</p>\n";
        return;
    }
    const std::vector<PixelPosition> shown = pixelsOfClass(result.analysis, PixelClass::Unexplained, kCroppedPixels);
    h << "<p>" << count << " pixel" << (count == 1 ? "" : "s") << ", at (x, y) from the top-left pixel; report.json's "
      << "<code>unexplainedPixels</code> lists the first " << kListedPixels << ". Each crop is the " << kCropSize << "&times;"
      << kCropSize << " pixels around one, enlarged " << kCropZoom << "&times;, the pixel itself framed.</p>\n"
      << "<table class=\"pixels\">\n<tr><th>#</th><th>x</th><th>y</th><th>raster RGB</th><th>trace RGB</th><th>raster</th>"
         "<th>trace</th><th>difference</th></tr>\n";
    for (std::size_t k = 0; k < shown.size(); ++k) {
        const PixelPosition& p = shown[k];
        h << "<tr><td>" << k + 1 << "</td><td>" << p.x << "</td><td>" << p.y << "</td><td>" << rgb(result.raster, p) << "</td><td>"
          << rgb(result.trace, p) << "</td><td>" << cropImage(result.raster, p, "raster") << "</td><td>"
          << cropImage(result.trace, p, "trace") << "</td><td>" << cropImage(result.diff, p, "difference") << "</td></tr>\n";
    }
    h << "</table>\n";
    if (count > shown.size()) h << "<p class=\"more\">and " << count - shown.size() << " more, not shown here.</p>\n";
}

// One picture that is the raster or the traced image, swapped in place by a click (or Enter): a
// difference shows as a flicker where side by side the eye misses it. It borrows the two images'
// data: URIs from the figures above rather than inlining them twice.
const char* const kAbScript = R"(<script>
(function () {
  var img = document.getElementById('ab-image'), label = document.getElementById('ab-label');
  var sources = {raster: document.getElementById('image-raster'), trace: document.getElementById('image-trace')};
  if (!img || !label || !sources.raster || !sources.trace) return;
  var shown = 'trace';
  function swap() {
    shown = shown === 'raster' ? 'trace' : 'raster';
    img.src = sources[shown].src;
    img.alt = shown;
    img.setAttribute('data-shown', shown);
    label.textContent = shown;
  }
  img.addEventListener('click', swap);
  img.addEventListener('keydown', function (e) {
    if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); swap(); }
  });
  swap();
})();
</script>
)";

json lineWidthsJson(const LineWidthReport& widths) {
    json out = json::object();
    for (int series = 0; series < kLineWidthSeriesCount; ++series) {
        const LineWidthStats& w = widths[series];
        out[lineWidthSeriesName(series)] = {{"count", w.count}, {"rejected", w.rejected}, {"median", w.median},
                                            {"p5", w.p5},       {"p95", w.p95},           {"mean", w.mean}};
    }
    return out;
}

// A histogram per series, then their numbers in a table.
void lineWidthsSection(std::ostringstream& h, const LineWidthReport& widths) {
    h << "<h2>Line widths</h2>\n<p>Full width at half darkness across the traced image's lines, in pixels, sampled at every "
         "place along them where the darkness crosses one half: the seed's N&middot;V line (its pixels as a mask) and each "
         "feature line kind (its line strength).</p>\n<div class=\"images\">\n";
    for (int series = 0; series < kLineWidthSeriesCount; ++series)
        h << "<figure>" << lineWidthHistogramSvg(lineWidthSeriesName(series), widths[series]) << "</figure>\n";
    h << "</div>\n<table>\n<tr><th class=\"l\">line</th><th>samples</th><th>median</th><th>p5</th><th>p95</th><th>mean</th>"
         "<th>rejected</th></tr>\n";
    for (int series = 0; series < kLineWidthSeriesCount; ++series) {
        const LineWidthStats& w = widths[series];
        h << "<tr><td class=\"l\">" << lineWidthSeriesName(series) << "</td><td>" << w.count << "</td>";
        for (double v : {w.median, w.p5, w.p95, w.mean}) h << "<td>" << (w.count ? format("%.2f", v) : "&ndash;") << "</td>";
        h << "<td>" << w.rejected << "</td></tr>\n";
    }
    h << "</table>\n";
}

}  // namespace

std::string reportJson(const CompareResult& result) {
    const CompareMetrics& m = result.analysis.metrics;
    const CompareRun& run = result.run;
    json classes = json::object();
    for (int c = 0; c < kPixelClassCount; ++c) classes[pixelClassInfo(PixelClass(c)).key] = m.classCounts[c];
    json categories = json::array();
    for (int c = 0; c < kBandCategoryCount; ++c) categories.push_back(bandCategoryName(c));
    json timings = json::object();
    for (const auto& [stage, seconds] : run.timings) timings[stage] = seconds;
    json unexplained = json::array();
    for (const PixelPosition& p : pixelsOfClass(result.analysis, PixelClass::Unexplained, kListedPixels))
        unexplained.push_back({p.x, p.y});
    json report = {
        {"passed", result.passed()},
        {"unexplained", m.unexplained()},
        {"scene", {{"raster", run.rasterSource}, {"trace", run.traceSource}, {"width", run.width}, {"height", run.height},
                   {"triangles", run.triangles}, {"shadows", run.shadows}}},
        {"raster", {{"device", run.device}, {"program", run.colorProgram}, {"probeProgram", run.probeProgram}}},
        {"settings", {{"tolerance", run.settings.tolerance}, {"bandEpsilon", run.settings.bandEpsilon},
                      {"silhouetteEpsilon", run.settings.silhouetteEpsilon}, {"depthTolerance", run.settings.depthTolerance},
                      {"rasterToon", toonJson(run.settings.rasterToon)},
                      {"traceToon", toonJson(run.settings.traceToon)}}},
        {"metrics",
         {{"pixels", m.pixels},
          {"identical", m.identical},
          {"identicalFraction", m.fraction(m.identical)},
          {"withinOneLevel", m.withinOneLevel},
          {"withinOneLevelFraction", m.fraction(m.withinOneLevel)},
          {"maxAbsDiff", m.maxAbsDiff},
          {"meanAbsDiff", m.meanAbsDiff},
          // JSON has no infinity: identical images have no finite PSNR.
          {"psnr", std::isfinite(m.psnr) ? json(m.psnr) : json(nullptr)},
          {"coverageIoU", m.coverageIoU},
          {"coverage", {{"raster", m.coveredRaster}, {"trace", m.coveredTrace}, {"both", m.coveredBoth}}},
          {"silhouetteIoU", m.silhouetteIoU},
          {"maxIntensityDelta", m.maxIntensityDelta},
          {"maxFacingDelta", m.maxFacingDelta},
          {"maxDepthDelta", m.maxDepthDelta},
          {"depthBeyondSlack", m.depthBeyondSlack},
          {"silhouette", {{"raster", m.lineRaster}, {"trace", m.lineTrace}, {"both", m.lineBoth}}}}},
        {"units", {{"maxAbsDiff", "8-bit levels (1 = 1/255)"}, {"meanAbsDiff", "8-bit levels, mean over pixels and RGB channels"},
                   {"psnr", "dB over RGB, peak 255; null when identical"},
                   {"maxDepthDelta", "window-space depth in [0, 1]; one 24-bit depth unit is 2^-24"},
                   {"depthBeyondSlack", "pixels on the same triangle in both whose depths differ by more than the float slack"},
                   {"lineWidths", "pixels: full width at half darkness across the traced lines; count samples, "
                                  "rejected crossings with no consistent opposite side"},
                   {"unexplainedPixels", "[x, y] from the top-left pixel, in row order, the first " + std::to_string(kListedPixels)}}},
        {"bandConfusion", {{"rows", "raster"}, {"columns", "trace"}, {"categories", categories}, {"counts", m.bandConfusion}}},
        {"classes", classes},
        {"lineWidths", lineWidthsJson(result.lineWidths)},
        {"unexplainedPixels", {{"count", m.unexplained()}, {"pixels", unexplained}}},
        {"notes", run.notes},
        {"timings", timings},
        {"files", {"raster.png", "trace.png", "diff.png", "side_by_side.png", "report.html"}},
    };
    return report.dump(2) + "\n";
}

std::string reportHtml(const CompareResult& result, const std::vector<EncodedImage>& images) {
    const CompareMetrics& m = result.analysis.metrics;
    const CompareRun& run = result.run;
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<title>celray compare: " << escapeHtml(run.traceSource) << "</title>\n"
      << "<style>\n"
         "body{font-family:system-ui,sans-serif;margin:24px;background:#f6f6f4;color:#222}\n"
         "h1{font-size:20px;margin:0 0 4px} h2{font-size:16px;margin:24px 0 8px}\n"
         ".verdict{display:inline-block;padding:2px 10px;border-radius:4px;color:#fff;font-weight:600}\n"
         ".pass{background:#2e7d32} .fail{background:#c62828}\n"
         ".images{display:flex;flex-wrap:wrap;gap:12px} figure{margin:0} figcaption{font-size:13px;color:#555}\n"
         "img{max-width:100%;border:1px solid #bbb;image-rendering:pixelated;display:block}\n"
         ".images img{width:min(100%,640px);height:auto}\n"
         "table{border-collapse:collapse;font-size:13px;background:#fff} td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}\n"
         "th{background:#eee} td.l,th.l{text-align:left}\n"
         ".swatch{display:inline-block;width:14px;height:14px;border:1px solid #444;vertical-align:middle}\n"
         "#ab-image{cursor:pointer;width:auto;max-width:100%;height:auto} #ab-label{font-weight:600}\n"
         "table.pixels td{vertical-align:middle} img.crop{width:128px;height:128px;border:0}\n"
         "</style>\n</head>\n<body>\n";
    h << "<h1>celray compare <span class=\"verdict " << (result.passed() ? "pass\">pass" : "fail\">fail") << "</span></h1>\n";
    h << "<p>" << escapeHtml(run.rasterSource == run.traceSource ? run.traceSource
                                                                  : "raster " + run.rasterSource + ", trace " + run.traceSource)
      << " &middot; " << run.width << "&times;" << run.height << " &middot; " << run.triangles << " triangles &middot; shadows "
      << (run.shadows ? "on" : "off") << "<br>raster: " << escapeHtml(run.colorProgram) << " on " << escapeHtml(run.device)
      << "</p>\n";

    h << "<div class=\"images\">\n";
    const EncodedImage* abImage = nullptr;  // the A/B view's size
    for (const EncodedImage& image : images) {
        const std::string stem = image.file.substr(0, image.file.rfind('.'));
        if (stem == "raster") abImage = &image;
        h << "<figure><img id=\"image-" << escapeHtml(stem) << "\" alt=\"" << escapeHtml(image.title) << "\" width=\"" << image.width << "\" height=\"" << image.height
          << "\" src=\"data:image/png;base64," << base64Encode(image.png) << "\"><figcaption>" << escapeHtml(image.title) << " ("
          << escapeHtml(image.file) << ")</figcaption></figure>\n";
    }
    h << "</div>\n";
    if (abImage)
        h << "<h2>A/B</h2>\n<figure><img id=\"ab-image\" tabindex=\"0\" role=\"button\" alt=\"raster or trace\" width=\""
          << abImage->width << "\" height=\"" << abImage->height << "\"><figcaption>showing <span id=\"ab-label\">raster</span>: "
          << "click the picture (or press Enter) to swap raster and trace</figcaption></figure>\n"
          << "<noscript><p>The A/B view needs JavaScript; raster.png and trace.png are above.</p></noscript>\n";

    h << "<h2>Metrics</h2>\n<table>\n";
    auto row = [&](const std::string& name, const std::string& value) {
        h << "<tr><td class=\"l\">" << name << "</td><td>" << value << "</td></tr>\n";
    };
    row("pixels", std::to_string(m.pixels));
    row("identical", countAndPercent(m.identical, m.pixels));
    row("within 1/255", countAndPercent(m.withinOneLevel, m.pixels));
    row("max abs difference", std::to_string(m.maxAbsDiff) + " / 255");
    row("mean abs difference", format("%.5f", m.meanAbsDiff) + " / 255");
    row("PSNR", std::isfinite(m.psnr) ? format("%.2f dB", m.psnr) : "&infin; (identical)");
    row("coverage IoU", format("%.6f", m.coverageIoU) + " (raster " + std::to_string(m.coveredRaster) + ", trace " +
                            std::to_string(m.coveredTrace) + ", both " + std::to_string(m.coveredBoth) + ")");
    row("silhouette-line IoU", format("%.6f", m.silhouetteIoU) + " (raster " + std::to_string(m.lineRaster) + ", trace " +
                                   std::to_string(m.lineTrace) + ", both " + std::to_string(m.lineBoth) + ")");
    row("max |&Delta; intensity|, same triangle", format("%.3g", m.maxIntensityDelta));
    row("max |&Delta; N&middot;V|, same triangle", format("%.3g", m.maxFacingDelta));
    row("max |&Delta; depth|, same triangle", format("%.3g", m.maxDepthDelta) + " (" +
                                                   format("%.1f", m.maxDepthDelta / kDepthUnit) + " 24-bit depth units; " +
                                                   std::to_string(m.depthBeyondSlack) + " beyond the float slack)");
    row("unexplained", m.unexplained() ? "<a href=\"#unexplained\">" + std::to_string(m.unexplained()) + "</a>" : "0");
    h << "</table>\n";

    h << "<h2>Pixel classes (diff.png legend)</h2>\n<table>\n<tr><th class=\"l\">class</th><th>pixels</th><th>share</th><th "
         "class=\"l\">meaning</th></tr>\n";
    for (int c = 0; c < kPixelClassCount; ++c) {
        const PixelClassInfo& info = pixelClassInfo(PixelClass(c));
        const std::string swatch = c == 0 ? "background:linear-gradient(90deg,#111,#444)" : "background:" + hexColor(info.color);
        h << "<tr><td class=\"l\"><span class=\"swatch\" style=\"" << swatch << "\"></span> " << info.label << "</td><td>"
          << m.classCounts[c] << "</td><td>" << percent(m.classCounts[c], m.pixels) << "</td><td class=\"l\">" << info.description
          << (c == 0 ? " (shown as the traced image, dimmed)" : "") << "</td></tr>\n";
    }
    h << "</table>\n<p>Rules apply in the order listed; tolerance " << run.settings.tolerance << "/255, band &epsilon; "
      << run.settings.bandEpsilon << ", silhouette &epsilon; " << run.settings.silhouetteEpsilon << ", depth tolerance "
      << run.settings.depthTolerance << " (" << format("%.0f", run.settings.depthTolerance / kDepthUnit)
      << " units of 2<sup>-24</sup>) plus 1/256 of the depth's change to a neighbour pixel (sub-pixel vertex snapping).</p>\n";
    unexplainedSection(h, result);
    lineWidthsSection(h, result.lineWidths);

    h << "<h2>Band confusion (rows: raster, columns: trace)</h2>\n<table>\n<tr><th></th>";
    for (int c = 0; c < kBandCategoryCount; ++c) h << "<th>" << bandCategoryName(c) << "</th>";
    h << "</tr>\n";
    for (int r = 0; r < kBandCategoryCount; ++r) {
        h << "<tr><th class=\"l\">" << bandCategoryName(r) << "</th>";
        for (int c = 0; c < kBandCategoryCount; ++c) h << "<td>" << m.bandConfusion[r][c] << "</td>";
        h << "</tr>\n";
    }
    h << "</table>\n<p>The raster band is that of the probe pass's intensity (the same vertex shader with a fragment shader "
         "that writes the intensity and N&middot;V), against the raster scene's thresholds; the traced band is the tracer's.</p>\n";

    if (!run.notes.empty()) {
        h << "<h2>Notes</h2>\n<ul>\n";
        for (const std::string& note : run.notes) h << "<li>" << escapeHtml(note) << "</li>\n";
        h << "</ul>\n";
    }
    h << "<h2>Timings</h2>\n<table>\n";
    for (const auto& [stage, seconds] : run.timings) row(escapeHtml(stage), format("%.3f s", seconds));
    h << "</table>\n" << kAbScript << "</body>\n</html>\n";
    return h.str();
}

}  // namespace celray
