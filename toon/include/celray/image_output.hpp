#pragma once
// How a render becomes an output image: coverage alpha, the colour space its values are written in,
// and the reconstruction filter that turns the sub-pixel samples of --samples into pixels
// (scenes/README.md, "image"). The defaults are the seed's output exactly: no alpha, raw values, box.
#include <string>
#include <vector>

#include <celray/parameter_table.hpp>

namespace celray {

// raw: the values a render computes are written as they are (the seed's RGBA8 framebuffer, no
// transfer curve): they are what the 8-bit image shows. srgb: the computed values are linear light
// and 8-bit outputs get the sRGB transfer curve.
enum class ColorSpace { Raw, Srgb };

enum class FilterType { Box, Gaussian, BlackmanHarris };

struct PixelFilter {
    FilterType type = FilterType::Box;
    float width = 1.0f;  // the diameter of the filter's support, in output pixels

    // The seed's reconstruction: each pixel the plain mean of its own samples (the fast path).
    bool isPixelBox() const { return type == FilterType::Box && width == 1.0f; }
};

inline constexpr float kMinFilterWidth = 1.0f;
inline constexpr float kMaxFilterWidth = 16.0f;

inline constexpr const char* kColorSpaceNames[] = {"raw", "srgb"};
inline constexpr const char* kFilterTypeNames[] = {"box", "gaussian", "blackman-harris"};

// The keys of image.filter (parameter_table.hpp); the width's default is the type's.
inline constexpr std::array<Field<PixelFilter>, 2> kFilterFields = {
    fields::choice<&PixelFilter::type>("type", kFilterTypeNames, "the reconstruction filter of the samples"),
    fields::number("width", &PixelFilter::width, between(kMinFilterWidth, kMaxFilterWidth),
                   "the diameter of the filter's support (box 1, gaussian and blackman-harris 3 when not given)", "pixels"),
};


// The scene file's names: "raw" / "srgb"; "box", "gaussian", "blackman-harris".
const char* colorSpaceName(ColorSpace space);
const char* filterTypeName(FilterType type);

// The filter's 1-D weight at `offset` pixels from a pixel's centre (0 outside its support); the
// 2-D filter is the product of two of them (separable). Not normalised.
double filterWeight(const PixelFilter& filter, double offset);

// The weights of the samples that reach one pixel along one axis, with `samples` stratified samples
// per pixel at (k + 0.5) / samples: taps[i] weighs the sample `first + i` sample positions from the
// pixel's own first sample. The same for every pixel; zero-weight ends are trimmed.
struct FilterTaps {
    int first = 0;
    std::vector<float> weights;
};
FilterTaps filterTaps(const PixelFilter& filter, int samples);

}  // namespace celray
