#pragma once
// Shares of pixels as text, for the command line's summary and report.html. Rounding must not say
// "100 %" while a pixel is outside, nor "0 %" while one is inside: a user reads those as "all" and
// "none", and one pixel is the difference a comparison exists to show.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace celray {

// n of total with `decimals` decimals, e.g. "99.998 %"; "> 99.999 %" where that would read 100 but
// n < total, "< 0.001 %" where it would read 0 but n > 0; "-" for no pixels.
inline std::string percentOf(std::size_t n, std::size_t total, int decimals) {
    if (total == 0) return "-";
    char text[64];
    auto print = [&](const char* prefix, double value) {
        std::snprintf(text, sizeof text, "%s%.*f %%", prefix, decimals, value);
        return std::string(text);
    };
    const double value = 100.0 * double(n) / double(total);
    const double step = std::pow(10.0, -decimals);  // one unit of the last decimal shown
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    const double shown = std::strtod(text, nullptr);  // what rounding would print
    if (n < total && shown >= 100.0) return print("> ", 100.0 - step);
    if (n > 0 && shown <= 0.0) return print("< ", step);
    return print("", value);
}

}  // namespace celray
