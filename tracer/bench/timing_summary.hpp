#pragma once
// Repeated measurements reduced to what the bench reports: the median (robust against a
// neighbour's compile job stealing a core for one repetition) and the minimum.
#include <limits>
#include <vector>

namespace celray::bench {

struct TimingSummary {
    double median = std::numeric_limits<double>::quiet_NaN();
    double min = std::numeric_limits<double>::quiet_NaN();
    int count = 0;
    bool valid() const { return count > 0; }
};

TimingSummary summarize(std::vector<double> seconds);

}  // namespace celray::bench
