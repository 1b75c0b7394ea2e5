#include "tracer/bench/timing_summary.hpp"

#include <algorithm>

namespace celray::bench {

TimingSummary summarize(std::vector<double> seconds) {
    TimingSummary summary;
    if (seconds.empty()) return summary;
    std::sort(seconds.begin(), seconds.end());
    const std::size_t n = seconds.size();
    summary.median = n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
    summary.min = seconds.front();
    summary.count = int(n);
    return summary;
}

}  // namespace celray::bench
