#include <celray/image_output.hpp>

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "toon/scene/image_output_names.hpp"

namespace celray {

bool parseColorSpace(const std::string& name, ColorSpace& out) {
    if (name == "raw") out = ColorSpace::Raw;
    else if (name == "srgb") out = ColorSpace::Srgb;
    else return false;
    return true;
}

const char* colorSpaceName(ColorSpace space) { return space == ColorSpace::Srgb ? "srgb" : "raw"; }

bool parseFilterType(const std::string& name, FilterType& out) {
    if (name == "box") out = FilterType::Box;
    else if (name == "gaussian") out = FilterType::Gaussian;
    else if (name == "blackman-harris") out = FilterType::BlackmanHarris;
    else return false;
    return true;
}

const char* filterTypeName(FilterType type) {
    switch (type) {
        case FilterType::Gaussian: return "gaussian";
        case FilterType::BlackmanHarris: return "blackman-harris";
        default: return "box";
    }
}

float defaultFilterWidth(FilterType type) { return type == FilterType::Box ? 1.0f : 3.0f; }

std::string checkFilterWidth(float width) {
    // Written so that NaN fails too.
    if (width >= kMinFilterWidth && width <= kMaxFilterWidth) return {};
    std::ostringstream text;
    text << "filter width " << width << " is outside [" << kMinFilterWidth << ", " << kMaxFilterWidth << "] pixels";
    return text.str();
}

std::string parsePixelFilter(const std::string& text, PixelFilter& out) {
    const std::size_t colon = text.find(':');
    const std::string name = text.substr(0, colon);
    PixelFilter filter;
    if (!parseFilterType(name, filter.type))
        return "unknown filter \"" + name + "\" (expected box, gaussian or blackman-harris)";
    filter.width = defaultFilterWidth(filter.type);
    if (colon != std::string::npos) {
        const std::string number = text.substr(colon + 1);
        char* end = nullptr;
        const double width = number.empty() ? 0.0 : std::strtod(number.c_str(), &end);
        if (number.empty() || *end != '\0') return "filter width \"" + number + "\" is not a number";
        filter.width = float(width);
        const std::string bad = checkFilterWidth(filter.width);
        if (!bad.empty()) return bad;
    }
    out = filter;
    return {};
}

double filterWeight(const PixelFilter& filter, double offset) {
    const double radius = 0.5 * double(filter.width);
    const double x = std::abs(offset);
    if (x > radius) return 0.0;
    switch (filter.type) {
        case FilterType::Gaussian: {
            // sigma = width / 6: the support ends at 3 sigma. The value there is subtracted so the
            // weight falls to 0 at the edge instead of stepping down to 1 % of the peak.
            const double sigma = double(filter.width) / 6.0;
            const auto g = [&](double d) { return std::exp(-d * d / (2.0 * sigma * sigma)); };
            return g(x) - g(radius);
        }
        case FilterType::BlackmanHarris: {
            // The four-term Blackman-Harris window over the support, t = 0 at one edge, 1 at the other.
            const double t = offset / double(filter.width) + 0.5;
            const double pi = 3.14159265358979323846;
            return 0.35875 - 0.48829 * std::cos(2.0 * pi * t) + 0.14128 * std::cos(4.0 * pi * t) - 0.01168 * std::cos(6.0 * pi * t);
        }
        default: return 1.0;
    }
}

FilterTaps filterTaps(const PixelFilter& filter, int samples) {
    // Sample k (counted from the pixel's own first sample) lies at (k + 0.5) / samples pixels from
    // the pixel's left edge, so (k + 0.5) / samples - 0.5 from its centre.
    const int reach = int(std::ceil(0.5 * double(filter.width))) * samples + samples;
    FilterTaps taps;
    taps.first = 0;
    bool started = false;
    for (int k = -reach; k < reach + samples; ++k) {
        // (2k + 1 - samples) / (2 samples): exact in the numerator, so the taps are exactly symmetric.
        const double w = filterWeight(filter, double(2 * k + 1 - samples) / double(2 * samples));
        if (!started && w <= 0.0) continue;
        if (!started) {
            started = true;
            taps.first = k;
        }
        taps.weights.push_back(float(w));
    }
    while (!taps.weights.empty() && taps.weights.back() <= 0.0f) taps.weights.pop_back();
    return taps;
}

}  // namespace celray
