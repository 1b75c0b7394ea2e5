#pragma once
// Private to tracer/embree: between steps 2 and 3 of the feature-line pass (feature_lines.hpp), the
// crossings chained into strokes and the strokes shorter than their style's minLength dropped.
//
// A stroke is what marching squares joins: the crossings of one grid cell are one stroke, and a
// crossing joins the strokes of the two cells beside its grid edge. Its length is the sum of its
// segments in pixels, as line_coverage.cpp draws them (a cell of two crossings one segment between
// them, of three or four a star to their centroid). Specks of noise (a lone crossing, a two-pixel
// dash of a bump's crease) go; a cube's edges and an outline, long strokes, stay. Whatever the
// kinds and owners: where two objects touch (a box on the ground) the nearer one, the owner,
// changes from grid edge to grid edge, and a depth line may turn into a crease along one fold;
// chained by kind or owner such an edge would fall apart into short strokes and vanish.
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_grid.hpp"

namespace celray {

// Marks Crossing::dropped on every crossing of a stroke shorter than its owner's minLength.
// Serial, so the same for any thread count; returns the crossings dropped.
std::size_t dropShortStrokes(LineGrid& grid, const LineFeatures& features);

}  // namespace celray
