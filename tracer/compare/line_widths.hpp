#pragma once
// The width of lines in an image, measured across them: what the feature lines' targets (a chosen
// width in pixels, whatever the distance, resolution or curvature) are checked against, and what
// the comparison's report plots for the seed's N.V line and each line kind.
//
// Input is a darkness image: per pixel 0 (no line) to 1 (the line covers the pixel), anti-aliased
// (fractional coverage) or binary, read as a bilinear surface through the pixel centres. Every
// place where the darkness crosses one half between two horizontally or vertically adjacent pixels
// is a seed on a line's edge. The edge's normal there is fitted to the neighbouring seeds of the
// same edge (a binary mask's staircase turns the gradient at every step; the fitted isoline does
// not), and the sample is the darkness integrated along that normal from the line's foot on one
// side to its foot on the other. For a line whose core is dark and whose edges are symmetric ramps
// (any filtered edge, a binary mask) that integral is its full width at half darkness, and unlike
// the distance between two interpolated crossings it does not depend on where the pixel centres
// fall: a box-filtered band of width w integrates to exactly w, where the crossings of a 1-pixel
// band can be 0.4 pixels off. A seed gives no sample where the march finds no consistent opposite
// side: no half-darkness crossing within maxWidth (a filled region), the gradient at either end
// across the march (a line's end, a junction), or a foot that is still dark (two lines touching).
// Each line is measured from one side only (the seeds where the darkness rises rightward or
// downward), so it is not counted twice.
#include <cstdint>
#include <vector>

#include <celray/compare_metrics.hpp>
#include <celray/lines.hpp>
#include "toon/image/framebuffer.hpp"

namespace celray {

// report.json's key of each LineWidthReport series: "silhouette", "outline", "crease", "depth", "material".
const char* lineWidthSeriesName(int series);

struct LineWidthOptions {
    // Marches longer than this find no opposite side: a filled region, not a line.
    float maxWidth = 64.0f;
    // Samples beyond this many are taken from evenly spaced seeds (in scan order, so the same
    // image gives the same samples), to bound the time a large render takes.
    std::size_t maxSamples = 20000;
};

// darkness is row-major, width x height, values 0-1. Throws Error when its size is not width*height.
LineWidthStats measureLineWidths(const std::vector<float>& darkness, int width, int height,
                                 const LineWidthOptions& options = {});

// The feature lines of one kind: lineStrength where lineKind has that bit, 0 elsewhere (several
// bits, kLineAllKinds for one, measure those kinds together). Count 0 when the render drew no lines.
LineWidthStats measureLineWidths(const Framebuffer& framebuffer, LineKind kind, const LineWidthOptions& options = {});

// The seed's N.V line: 1 where the pixel's record is a silhouette pixel, 0 elsewhere. Throws Error
// when the framebuffer kept no records.
LineWidthStats measureSilhouetteWidths(const Framebuffer& framebuffer, const LineWidthOptions& options = {});

// All five series of the report; the silhouette's is empty (count 0) without records.
LineWidthReport measureAllLineWidths(const Framebuffer& framebuffer, const LineWidthOptions& options = {});

// The distribution of a set of samples (sorted into the result).
LineWidthStats summarizeLineWidths(std::vector<float> samples, std::size_t rejected);

}  // namespace celray
