#include "toon/shading/field_check.hpp"

#include <cstdio>

namespace celray {

bool inFieldRange(const FieldRange& range, double value) {
    if (!std::isfinite(value)) return false;
    const bool low = range.minOpen ? value > range.min : value >= range.min;
    const bool high = range.maxOpen ? value < range.max : value <= range.max;
    return low && high;
}

std::string fieldNumberText(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    // %g writes 1e-06 and 1e+06; the docs write 1e-6 and 1e6.
    std::string out = text;
    const std::size_t e = out.find('e');
    if (e == std::string::npos) return out;
    std::string mantissa = out.substr(0, e), exponent = out.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
    while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
    return mantissa + "e" + (negative ? "-" : "") + exponent;
}

std::string fieldRangeText(const FieldRange& range, FieldType type, const char* unit) {
    const bool vector = type == FieldType::Color || type == FieldType::Vec3;
    std::string text = vector ? "components must be " : "must be ";
    const bool hasMin = std::isfinite(range.min), hasMax = std::isfinite(range.max);
    if (!hasMin && !hasMax) text += "finite";
    else if (hasMin && hasMax && !range.minOpen && !range.maxOpen)
        text += "between " + fieldNumberText(range.min) + " and " + fieldNumberText(range.max);
    else if (hasMin && hasMax)
        text += std::string("in ") + (range.minOpen ? "(" : "[") + fieldNumberText(range.min) + ", " + fieldNumberText(range.max) +
                (range.maxOpen ? ")" : "]");
    else if (hasMin)
        text += range.minOpen ? "above " + fieldNumberText(range.min) : fieldNumberText(range.min) + " or more";
    else
        text += range.maxOpen ? "below " + fieldNumberText(range.max) : fieldNumberText(range.max) + " or less";
    if (unit && *unit) text += std::string(" ") + unit;
    return text;
}

}  // namespace celray
