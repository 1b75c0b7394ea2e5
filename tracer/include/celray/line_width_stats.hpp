#pragma once
// How wide a render's lines are, in pixels: the distribution of many width samples taken across
// them, at many places along them (tracer/compare/line_widths.hpp takes them). The comparison's
// report carries one distribution for the seed's N.V line and one for each feature line kind.
#include <array>
#include <cstddef>
#include <vector>

namespace celray {

struct LineWidthStats {
    std::size_t count = 0;     // width samples kept
    std::size_t rejected = 0;  // half-darkness crossings whose march found no consistent opposite side
    // Pixels of the output image; all 0 when count is 0. Percentiles interpolate between samples.
    double median = 0.0, p5 = 0.0, p95 = 0.0, mean = 0.0;
    std::vector<float> samples;  // every kept width, ascending
};

// The series of a report, in this order: the seed's N.V line, then the feature line kinds in
// LineKind bit order (outline, crease, depth, material).
constexpr int kLineWidthSeriesCount = 5;
using LineWidthReport = std::array<LineWidthStats, kLineWidthSeriesCount>;

}  // namespace celray
