#pragma once
// Private to tracer/embree: the quick test the feature-line pass runs before its exact one.
//
// On a finely tessellated object nearly every two neighbouring pixel centres see different
// triangles, and the exact test (LineFeatures::fromHit, then classify) costs a dozen double
// divisions per point. RowSurfaces computes the same surfaces for a whole grid row at once, in
// flat arrays a loop the compiler vectorises, and mayHaveLine() asks whether two points of one
// object could hold a depth, material or crease line. It answers "no" only with a margin (a
// millionth of the depth threshold, 1e-9 of the crease cosine, 1e-12 of the coordinates) far
// wider than any rounding by which these values could differ from the exact test's; otherwise the
// pair goes to the exact test. So the lines, and the image, are the same as without it.
#include <cstdint>
#include <vector>

#include "toon/image/framebuffer.hpp"
#include "tracer/embree/lines/line_features.hpp"

namespace celray {

// The row-independent part of the grid's rays: c0 * ndcX of each grid column
// (RayCamera::rayInRow's ndcX * step), per component.
struct GridColumns {
    GridColumns(const RayCamera::Row& anyRow, const std::vector<double>& windowX);
    std::vector<double> step[4];
};

class RowSurfaces {
public:
    explicit RowSurfaces(int width);
    // The surfaces of grid row `hits` (width points), whose rays are `row`'s; points without a
    // hit are skipped (never asked about).
    void compute(const LineHit* hits, const RayCamera::Row& row, const GridColumns& columns, const LineFeatures& features);

    // Whether points i of this row and k of `other` (or of this row), both on `object` and on
    // different triangles, may hold a line of a kind the object draws. False only where the exact
    // test finds none.
    bool mayHaveLine(int i, const RowSurfaces& other, int k, std::uint32_t object, const LineFeatures& features) const;

private:
    std::vector<double> px_, py_, pz_;  // the hit point
    std::vector<double> nx_, ny_, nz_;  // the unit face normal turned towards the eye
    std::vector<double> distanceSquared_, magnitude_;  // from the ray's origin; largest coordinate
    std::vector<std::uint8_t> uncertain_;  // the normal is nearly edge-on: which way it turns is left to the exact test
    std::vector<std::uint32_t> material_;
};

// Whether the quick test rules out a line between hits a (point ia of rowA) and b (point ib of
// rowB): both on one object that draws lines on its own surface, and no line possible. Never
// with null rows (no quick test this pass).
inline bool ruledOut(const LineFeatures& features, const LineHit& a, const LineHit& b, const RowSurfaces* rowA, int ia,
                     const RowSurfaces* rowB, int ib) {
    return rowA && a.object == b.object && features.needsSurfaces(a.object, a.object) && !rowA->mayHaveLine(ia, *rowB, ib, a.object, features);
}

}  // namespace celray
