#pragma once
// Private to tracer/embree: between steps 2 and 3 of the feature-line pass (feature_lines.hpp), the
// crossings chained into strokes and the strokes shorter than their style's minLength dropped.
//
// A stroke is what marching squares joins: the crossings of one grid cell of one kind and owner
// are one stroke, and a crossing joins the strokes of the two cells beside its grid edge. Its
// length is the sum of its segments in pixels, as line_coverage.cpp draws them (a cell of two
// crossings one segment between them, of three or four a star to their centroid). Specks of
// noise (a lone crossing, a two-pixel dash of a bump's crease) go; a cube's edges and an
// outline, long strokes, stay. Chaining by kind keeps a short crease dash that touches the
// outline from living on the outline's length.
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_grid.hpp"

namespace celray {

// Marks Crossing::dropped on every crossing of a stroke shorter than its owner's minLength.
// Serial, so the same for any thread count; returns the crossings dropped.
std::size_t dropShortStrokes(LineGrid& grid, const LineFeatures& features);

}  // namespace celray
