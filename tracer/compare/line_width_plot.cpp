#include "tracer/compare/line_width_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace celray {

namespace {

constexpr int kWidth = 320, kHeight = 150;
constexpr int kLeft = 10, kRight = 26, kTop = 36, kBottom = 22;  // room for the labels
// Quarter-pixel bins show a binary line's staircase steps and an anti-aliased line's spread alike.
constexpr double kBin = 0.25;

std::string number(double value, const char* pattern = "%.2f") {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

}  // namespace

std::string lineWidthHistogramSvg(const std::string& name, const LineWidthStats& stats) {
    std::ostringstream s;
    s << "<svg class=\"widths\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" viewBox=\"0 0 " << kWidth << " "
      << kHeight << "\" role=\"img\" aria-label=\"" << name << " line widths\">\n"
      << "<rect width=\"" << kWidth << "\" height=\"" << kHeight << "\" fill=\"#fff\" stroke=\"#bbb\"/>\n"
      << "<text x=\"" << kLeft << "\" y=\"14\" font-size=\"12\" font-weight=\"600\">" << name << "</text>\n";
    if (stats.count == 0 || stats.samples.empty()) {
        s << "<text x=\"" << kWidth / 2 << "\" y=\"" << kHeight / 2 << "\" font-size=\"12\" text-anchor=\"middle\" fill=\"#777\">"
          << "no line of this kind</text>\n</svg>";
        return s.str();
    }
    s << "<text x=\"" << kWidth - 10 << "\" y=\"14\" font-size=\"11\" text-anchor=\"end\">" << stats.count
      << " samples</text>\n";

    // The range: the 5th to 95th percentile with a pixel either side; the tails go in the end bins.
    const double low = std::max(0.0, std::floor(stats.p5 - 1.0));
    const double high = std::max(low + 2.0, std::ceil(stats.p95 + 1.0));
    const int bins = int(std::lround((high - low) / kBin));
    std::vector<std::size_t> counts(std::size_t(bins), 0);
    for (float w : stats.samples) counts[std::size_t(std::clamp(int(std::floor((w - low) / kBin)), 0, bins - 1))]++;
    const std::size_t tallest = *std::max_element(counts.begin(), counts.end());

    const double plotWidth = kWidth - kLeft - kRight, plotHeight = kHeight - kTop - kBottom;
    auto xOf = [&](double width) { return kLeft + (width - low) / (high - low) * plotWidth; };
    const double barWidth = plotWidth / bins;
    for (int b = 0; b < bins; ++b) {
        if (counts[b] == 0) continue;
        const double h = plotHeight * double(counts[b]) / double(tallest);
        s << "<rect x=\"" << number(kLeft + b * barWidth) << "\" y=\"" << number(kTop + plotHeight - h) << "\" width=\""
          << number(std::max(1.0, barWidth - 1.0)) << "\" height=\"" << number(h) << "\" fill=\"#6b8fc7\"/>\n";
    }
    // The axis, a tick per pixel of width.
    const double axisY = kTop + plotHeight;
    s << "<line x1=\"" << kLeft << "\" y1=\"" << number(axisY) << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << number(axisY)
      << "\" stroke=\"#444\"/>\n";
    const int step = high - low > 16.0 ? int(std::ceil((high - low) / 8.0)) : 1;
    for (double tick = low; tick <= high + 1e-9; tick += step)
        s << "<text x=\"" << number(xOf(tick)) << "\" y=\"" << number(axisY + 14) << "\" font-size=\"10\" text-anchor=\"middle\">"
          << number(tick, "%.0f") << "</text>\n";
    s << "<text x=\"" << kWidth - 4 << "\" y=\"" << number(axisY + 14) << "\" font-size=\"10\" text-anchor=\"end\" fill=\"#555\">px"
      << "</text>\n";

    struct Marker {
        const char* label;
        double value;
        const char* dash;
    };
    const Marker markers[] = {{"p5", stats.p5, "3,2"}, {"median", stats.median, ""}, {"p95", stats.p95, "3,2"}};
    for (const Marker& m : markers) {
        const double x = xOf(m.value);
        s << "<line x1=\"" << number(x) << "\" y1=\"" << kTop << "\" x2=\"" << number(x) << "\" y2=\"" << number(axisY)
          << "\" stroke=\"#c62828\"" << (*m.dash ? std::string(" stroke-dasharray=\"") + m.dash + "\"" : "") << "/>\n";
    }
    s << "<text x=\"" << kLeft << "\" y=\"28\" font-size=\"11\" fill=\"#c62828\">median " << number(stats.median) << " px, p5 "
      << number(stats.p5) << ", p95 " << number(stats.p95) << "</text>\n</svg>";
    return s.str();
}

}  // namespace celray
