#pragma once
// Comparing a render with its golden image: how many pixels differ and by how much, checked against
// a stated threshold, and the failure message a developer acts on (which file, how many pixels,
// the largest difference, where the actual image was written, how to regenerate on purpose).
#include <array>
#include <cstddef>
#include <string>

#include <celray/image.hpp>

namespace celray::golden {

// What a render may differ from its golden by. A pixel "differs" when any channel differs at all;
// its difference is that of its worst channel, in 8-bit levels.
struct Threshold {
    std::size_t maxDiffering = 0;  // pixels that may differ at all,
    int maxLevel = 0;              // by at most this much,
    std::size_t maxOutliers = 0;   // except this many, which may differ by any amount: a toon shader
                                   // turns a last-bit difference at a band or silhouette boundary
                                   // into a jump of a whole band (tests/golden/README.md)
    std::string describe() const;
};

// A pixel count from a fraction of the image's pixels (rounded down): thresholds are stated as a
// share of the image so that they mean the same at every scene size.
std::size_t pixelsFromFraction(double fraction, int width, int height);

struct ImageDifference {
    bool sameShape = true;       // width, height and channel count agree
    std::size_t pixels = 0;      // of the golden
    std::size_t differing = 0;   // pixels where any channel differs
    int maxLevel = 0;            // largest channel difference
    int worstX = -1, worstY = -1;
    std::array<std::size_t, 256> histogram{};  // pixels by their difference
    std::size_t over(int level) const;         // pixels that differ by more than `level`
    bool within(const Threshold& threshold) const {
        return sameShape && differing <= threshold.maxDiffering && over(threshold.maxLevel) <= threshold.maxOutliers;
    }
};

ImageDifference diffImages(const Image8& golden, const Image8& actual);

// The message of a failed comparison. `actualPath` is where the render was written for a look.
std::string failureMessage(const std::string& goldenPath, const Image8& golden, const Image8& actual,
                           const ImageDifference& difference, const Threshold& threshold, const std::string& actualPath,
                           const std::string& regenerateCommand);

}  // namespace celray::golden
