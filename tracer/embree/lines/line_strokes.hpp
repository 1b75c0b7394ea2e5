#pragma once
// Private to tracer/embree: the chain step of the feature-line pass. The marching-squares segments
// of line_coverage.cpp know one grid cell each; a stroke is what they make once chained through
// the points they share (neighbouring cells compute the crossing on their common grid edge from
// the same numbers, so the points are equal bit for bit). Styling that reads a stroke as a whole
// (the taper at its ends; a minimum length) asks this step rather than chaining again.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

struct StrokeSegment {
    glm::dvec2 a, b;  // pixel units; a == b for a line that ends inside its cell
};

struct StrokeChains {
    // Per segment: the stroke (the connected set of segments) it belongs to, numbered in the order
    // of the segments' first appearance.
    std::vector<std::uint32_t> stroke;
    std::vector<double> strokeLength;  // per stroke: the sum of its segments' lengths, pixels
    // Per segment: the length along the stroke from its end a, and from b, to the nearest free end
    // (a point only one segment reaches, or only point segments: a lone dot); a junction of three or more continues the line and a
    // point on the image's border is where the frame cuts it, so neither is an end. Infinite on a
    // stroke without one (a closed outline).
    std::vector<double> toEndA, toEndB;
};

// Deterministic: the result depends on the segments and their order only. `width`, `height`: the
// image in pixels; points within `border` pixels of its edges are not free ends.
StrokeChains chainStrokes(const std::vector<StrokeSegment>& segments, double width, double height, double border);

}  // namespace celray
