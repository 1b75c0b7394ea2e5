#pragma once
// Private to tracer/embree: step 3 of the feature-line pass (feature_lines.hpp), the crossings of
// each grid cell joined into segments and every pixel's coverage by a band of its style's width
// around its nearest segment, composited into the framebuffer.
#include <celray/trace.hpp>
#include "toon/image/framebuffer.hpp"
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_grid.hpp"

namespace celray {

// Thrown from the pass's parallel loops when options.cancel is set.
class LinesCancelled {};

// Fills framebuffer.lineStrength and lineKind with keepPlanes (allocated by the caller) and
// composites the lines into framebuffer.color; coverAlpha: the ink covers the alpha too.
void drawLineCoverage(const LineGrid& grid, const LineFeatures& features, Framebuffer& framebuffer, bool keepPlanes, bool coverAlpha,
                      const RenderOptions& options);

}  // namespace celray
