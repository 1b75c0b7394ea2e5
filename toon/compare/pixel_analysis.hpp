#pragma once
// The comparison's arithmetic: given the two images and what each back end knows per pixel (the
// tracer's PixelRecord, the raster's probe pass), the metrics and one PixelClass per pixel. Pure
// functions of their inputs, so a test can feed them hand-made images.
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "toon/compare/pixel_class.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/shading/toon_preset.hpp"
#include "tracer/framebuffer.hpp"
#include "tracer/image_io.hpp"
#include "tracer/scene/mesh.hpp"

namespace celray::compare {

// Rows and columns of the band confusion matrix.
enum class BandCategory { Background = 0, Low = 1, Mid = 2, Highlight = 3 };
constexpr int kBandCategoryCount = 4;
const char* bandCategoryName(int category);

struct AnalysisSettings {
    ToonPreset rasterToon;  // thresholds the raster side's values are measured against
    ToonPreset traceToon;   // and the tracer's
    float bandEpsilon = kDefaultBandEpsilon;
    float silhouetteEpsilon = kDefaultSilhouetteEpsilon;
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

// Images are RGB8 of the same size; records and probe hold one entry per pixel. meshes[i] is the
// mesh of object i (the traced scene's), used to tell whether two triangles touch; without it two
// triangles of one object count as touching only where each side sees the other's triangle next to
// the pixel. Throws Error on mismatched sizes.
PixelAnalysis analyzePixels(const Image8& raster, const raster::RasterProbe& probe, const Image8& trace,
                            const std::vector<PixelRecord>& records, const AnalysisSettings& settings,
                            const std::vector<const TriangleMesh*>& meshes = {});

}  // namespace celray::compare
