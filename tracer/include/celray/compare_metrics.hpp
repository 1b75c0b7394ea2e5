#pragma once
// What celray compare measures: the class of every differing pixel, the metrics over the image and
// the widths of the traced image's lines.
//
// Why a raster pixel and a traced pixel differ. Every pixel gets exactly one class; the first rule
// that applies wins, in this order:
//
//   identical            all three 8-bit channels equal
//   rounding             no channel differs by more than the tolerance (1/255 by default): the two
//                        back ends' float arithmetic differs in the last bits (llvmpipe's varying
//                        interpolation vs the tracer's hit point) and the 8-bit rounding falls apart
//   coverage edge        the two images see a different surface at this pixel, and it is an edge
//                        that moved by less than a pixel: for another object (or background), each
//                        side's object is within the other image's 3x3 neighbourhood; for another
//                        triangle of the same object, the two triangles share a corner (or, as for
//                        objects, each is within the other image's 3x3 neighbourhood)
//   depth precision      both back ends see a surface, not the same one (another object, or another
//                        triangle of the same object, with no edge nearby), and the two surfaces'
//                        window-space depths at this pixel (the raster's gl_FragCoord.z, the
//                        tracer's hit projected as OpenGL would) differ by at most one unit of the
//                        24-bit depth buffer plus float slack (kDefaultDepthTolerance) plus 1/256 of
//                        the traced depth's largest change to a 4-neighbour on the same object
//                        (kDepthSnapFraction): which one wins the depth test there is rounding
//                        (z-fighting, surfaces that cross), not a disagreement
//   line                 the tracer drew a feature line over this pixel (its line strength is above
//                        0); the raster version draws none. Before shadow: where a line is drawn,
//                        the pixel's colour is mostly the line's, whatever the light under it
//   shadow               the tracer's shadow rays are on and found this point's light blocked; the
//                        seed's raster program casts no shadows
//   silhouette boundary  |N.V - silhouetteThreshold| <= e_s in either back end
//   band boundary        |intensity - bandThreshold| or |intensity - highlightThreshold| <= e_b in
//                        either back end
//   where e = epsilon + half the value's largest change to a 4-neighbour on the same object in the
//   traced image: where the value changes fast (near the silhouette, on coarse meshes) a threshold
//   half a pixel away is still the same boundary, shifted by sub-pixel differences in sampling
//   unexplained          none of the above: a real disagreement
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <celray/toon_preset.hpp>

namespace celray {

enum class PixelClass : std::uint8_t {
    Identical,
    Rounding,
    CoverageEdge,
    DepthPrecision,
    Line,
    Shadow,
    AmbientOcclusion,
    MirrorGlass,  // a mirror's or glass's bounces replaced part of the traced colour
    SilhouetteBoundary,
    BandBoundary,
    Texture,
    TransparentLayers,
    Unexplained,
};

constexpr int kPixelClassCount = 13;

struct PixelClassInfo {
    const char* key;          // report.json key
    const char* label;        // report.html legend
    const char* description;
    std::array<std::uint8_t, 3> color;  // diff.png colour; identical pixels are the dimmed trace instead
};

const PixelClassInfo& pixelClassInfo(PixelClass c);

// The default epsilons. On the bundled scenes llvmpipe and the tracer agree on intensity and N.V to
// 1e-5 or better at nearly every pixel where both see the same triangle, and to 5e-4 at worst
// (llvmpipe snaps vertices to 1/256 pixel, which moves interpolated normals where they vary fast);
// 1e-3 is above that and far below any threshold change a user would make.
constexpr float kDefaultBandEpsilon = 1e-3f;
constexpr float kDefaultSilhouetteEpsilon = 1e-3f;

// One step of a 24-bit depth buffer: two surfaces closer than this have the same stored depth, and
// which one the depth test keeps depends on drawing order and rounding.
constexpr float kDepthUnit = 1.0f / 16777216.0f;  // 2^-24
// Float slack on top: perspective puts most of a scene's depths above 0.95, where a float's own step
// is 2^-24, one depth unit, and the raster's depth is rounded in the vertex transform, the divide,
// the viewport mapping and the interpolation (the tracer's is projected in double). Where both see
// the same triangle the bundled scenes' two depths differ by 0, 1 or 2 units at 99.99 % of pixels and
// by 3 at most (llvmpipe), once the snapping below is allowed for.
constexpr float kDepthFloatSlack = 3.0f * kDepthUnit;
constexpr float kDefaultDepthTolerance = kDepthUnit + kDepthFloatSlack;
// llvmpipe (like most GPUs) snaps vertex positions to 1/256 pixel, which shifts the depth plane it
// interpolates by up to 1/512 pixel in x and in y: on a steep surface that is worth more than the
// float rounding (7 units where the depth changes by 8750 units a pixel, on sphere_point).
constexpr float kDepthSnapFraction = 1.0f / 256.0f;

// Rows and columns of the band confusion matrix.
enum class BandCategory { Background = 0, Low = 1, Mid = 2, Highlight = 3 };
constexpr int kBandCategoryCount = 4;

struct AnalysisSettings {
    ToonPreset rasterToon;  // thresholds the raster side's values are measured against
    ToonPreset traceToon;   // and the tracer's
    float bandEpsilon = kDefaultBandEpsilon;
    float silhouetteEpsilon = kDefaultSilhouetteEpsilon;
    float depthTolerance = kDefaultDepthTolerance;  // window-space depth, for the depth-precision class
    int tolerance = 1;      // 8-bit levels; a pixel within it is "rounding"
};

struct CompareMetrics {
    int width = 0, height = 0;
    std::size_t pixels = 0;
    std::size_t identical = 0;
    std::size_t withinOneLevel = 0;   // no channel off by more than 1/255; identical ones included
    int tolerance = 1;                // the rounding class's bound, in 8-bit levels
    int maxAbsDiff = 0;               // 8-bit levels, over channels
    double meanAbsDiff = 0.0;         // 8-bit levels, mean over pixels and channels
    double psnr = std::numeric_limits<double>::infinity();  // dB over RGB; infinite when identical

    // Coverage: pixels where a surface was hit (raster: the probe pass; trace: the PixelRecord).
    std::size_t coveredRaster = 0, coveredTrace = 0, coveredBoth = 0;
    double coverageIoU = 1.0;
    // Silhouette line: covered pixels written as exactly (0, 0, 0), the seed's line colour, in
    // each image, so a raster program that draws no lines scores as such.
    std::size_t lineRaster = 0, lineTrace = 0, lineBoth = 0;
    double silhouetteIoU = 1.0;

    // Over pixels where both back ends see the same triangle: how far apart their intensity and
    // N.V are. This is the evidence behind the epsilons.
    float maxIntensityDelta = 0.0f;
    float maxFacingDelta = 0.0f;
    float maxDepthDelta = 0.0f;       // window-space depth
    // Of those pixels, how many have depths further apart than the depth-precision bound less the
    // buffer's unit: 0 when the slack covers the two back ends' agreement, as it should.
    std::size_t depthBeyondSlack = 0;

    // bandConfusion[raster][trace]; bands from the intensities against each side's thresholds.
    std::array<std::array<std::size_t, kBandCategoryCount>, kBandCategoryCount> bandConfusion{};
    std::array<std::size_t, kPixelClassCount> classCounts{};

    std::size_t count(PixelClass c) const { return classCounts[static_cast<int>(c)]; }
    std::size_t unexplained() const { return count(PixelClass::Unexplained); }
    double fraction(std::size_t n) const { return pixels ? double(n) / double(pixels) : 0.0; }
};

struct PixelAnalysis {
    CompareMetrics metrics;
    std::vector<PixelClass> classes;  // one per pixel, top row first
};

// How wide a render's lines are, in pixels: the distribution of many width samples taken across
// them, at many places along them (tracer/compare/line_widths.hpp takes them). The comparison's
// report carries one distribution for the seed's N.V line and one for each feature line kind.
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
