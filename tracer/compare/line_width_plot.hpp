#pragma once
// report.html's picture of a line-width distribution: an inline SVG histogram (no xmlns, no
// external anything: the page loads nothing) with the median and the 5th and 95th percentiles
// marked and labelled.
#include <string>

#include <celray/compare_metrics.hpp>

namespace celray {

// name titles the plot ("outline"); a series with no samples gets a plot that says so.
std::string lineWidthHistogramSvg(const std::string& name, const LineWidthStats& stats);

}  // namespace celray
