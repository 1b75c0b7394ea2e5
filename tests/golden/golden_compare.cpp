#include "tests/golden/golden_compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace celray::golden {

std::string Threshold::describe() const {
    if (maxDiffering == 0) return "0 differing pixels";
    return "at most " + std::to_string(maxDiffering) + " pixels differing, all but " + std::to_string(maxOutliers) +
           " of them by at most " + std::to_string(maxLevel) + "/255";
}

std::size_t ImageDifference::over(int level) const {
    std::size_t count = 0;
    for (int v = std::max(level + 1, 0); v < 256; ++v) count += histogram[std::size_t(v)];
    return count;
}

std::size_t pixelsFromFraction(double fraction, int width, int height) {
    return std::size_t(fraction * double(width) * double(height));
}

ImageDifference diffImages(const Image8& golden, const Image8& actual) {
    ImageDifference d;
    d.pixels = std::size_t(golden.width) * std::size_t(golden.height);
    if (golden.width != actual.width || golden.height != actual.height || golden.channels != actual.channels ||
        golden.pixels.size() != actual.pixels.size()) {
        d.sameShape = false;
        return d;
    }
    const int channels = golden.channels;
    for (std::size_t i = 0; i < d.pixels; ++i) {
        int worst = 0;
        for (int c = 0; c < channels; ++c) {
            const std::size_t k = i * std::size_t(channels) + std::size_t(c);
            worst = std::max(worst, std::abs(int(golden.pixels[k]) - int(actual.pixels[k])));
        }
        ++d.histogram[std::size_t(worst)];
        if (worst == 0) continue;
        ++d.differing;
        if (worst > d.maxLevel) {
            d.maxLevel = worst;
            d.worstX = int(i % std::size_t(golden.width));
            d.worstY = int(i / std::size_t(golden.width));
        }
    }
    return d;
}

namespace {

std::string shape(const Image8& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" + std::to_string(image.channels);
}

}  // namespace

std::string failureMessage(const std::string& goldenPath, const Image8& golden, const Image8& actual,
                           const ImageDifference& d, const Threshold& threshold, const std::string& actualPath,
                           const std::string& regenerateCommand) {
    std::string message = goldenPath + ": ";
    if (!d.sameShape) {
        message += "the golden is " + shape(golden) + ", the render " + shape(actual) + " (width x height x channels)";
    } else {
        char text[512];
        std::snprintf(text, sizeof text,
                      "%zu of %zu pixels (%.4f %%) differ, %zu of them by more than %d/255, max difference %d/255 at (%d, %d); "
                      "allowed: %s",
                      d.differing, d.pixels, 100.0 * double(d.differing) / double(std::max<std::size_t>(d.pixels, 1)),
                      d.over(threshold.maxLevel), threshold.maxLevel, d.maxLevel, d.worstX, d.worstY,
                      threshold.describe().c_str());
        message += text;
    }
    message += ".\n  the render is at " + actualPath +
               "\n  if the look changed on purpose, regenerate the goldens and README pictures with\n    " +
               regenerateCommand + "\n  and say in the commit why the look changed (tests/golden/README.md)";
    return message;
}

}  // namespace celray::golden
