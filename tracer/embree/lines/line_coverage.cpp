#include "tracer/embree/lines/line_coverage.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "tracer/embree/lines/line_strokes.hpp"

namespace celray {

namespace {

struct ContourPoint {
    glm::dvec2 p;
    const Crossing* crossing;
};

struct Segment {
    glm::dvec2 a, b;
    const Crossing* crossing;  // whose kind and owner the segment carries
};

// The contour of one grid cell from the crossings on its four edges (marching squares): two make
// a segment, one a point (a line ending inside the cell), three or four a star to their centroid
// (where lines meet).
int cellSegments(const LineGrid& grid, int i, int j, const LineFeatures& features, Segment out[4]) {
    ContourPoint points[4];
    int n = 0;
    // A crossing of a stroke too short to draw (short_strokes.hpp) is as if it were not there.
    auto kept = [](const Crossing* c) { return c && !c->dropped ? c : nullptr; };
    const Crossing* top = kept(findCrossing(grid.across[std::size_t(j)], i));
    const Crossing* right = kept(findCrossing(grid.down[std::size_t(j)], i + 1));
    const Crossing* bottom = kept(findCrossing(grid.across[std::size_t(j) + 1], i));
    const Crossing* left = kept(findCrossing(grid.down[std::size_t(j)], i));
    if (top) points[n++] = {{grid.x(i + double(top->t)), grid.y(j)}, top};
    if (right) points[n++] = {{grid.x(i + 1), grid.y(j + double(right->t))}, right};
    if (bottom) points[n++] = {{grid.x(i + double(bottom->t)), grid.y(j + 1)}, bottom};
    if (left) points[n++] = {{grid.x(i), grid.y(j + double(left->t))}, left};
    if (n == 0) return 0;
    if (n == 1) {
        out[0] = {points[0].p, points[0].p, points[0].crossing};
        return 1;
    }
    if (n == 2) {
        const Crossing* a = points[0].crossing;
        const Crossing* b = points[1].crossing;
        const bool bWins = features.style(b->owner).priority > features.style(a->owner).priority;
        out[0] = {points[0].p, points[1].p, bWins ? b : a};
        return 1;
    }
    glm::dvec2 centre(0.0);
    for (int k = 0; k < n; ++k) centre += points[k].p;
    centre /= double(n);
    for (int k = 0; k < n; ++k) out[k] = {points[k].p, centre, points[k].crossing};
    return n;
}

// The coverage (bandCoverage) of pixels x0..x1 of rows y0..y1 by a band of half-width `half`
// around the segment from a to a + ab, into out (row after row): the arithmetic of
// distanceToSegment and bandCoverage, operation for operation, in a loop that vectorises. Each
// lane rounds as the scalar code does (no fused multiply-add, exact division and square root), so
// the values are the same bits; it is compiled for AVX2 too. `zero` and `one` are 0 and 1 passed
// in: GCC if-converts the selects (std::min, std::max, std::clamp) against a variable but not
// against a literal 0.
__attribute__((target_clones("avx2", "default"))) void blockCoverage(double ax, double ay, double abx, double aby, double half,
                                                                     double zero, double one, int x0, int x1, int y0, int y1,
                                                                     float* __restrict out) {
    const double lengthSquared = abx * abx + aby * aby;
    const bool along = lengthSquared > 0.0;  // a point otherwise: t = 0
    for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5, dy = py - ay;
        float* __restrict row = out + std::size_t(y - y0) * std::size_t(x1 - x0 + 1);
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5;
            const double projection = ((px - ax) * abx + dy * aby) / lengthSquared;
            const double t = along ? std::clamp(projection, zero, one) : zero;
            const double ex = px - (ax + abx * t), ey = py - (ay + aby * t);
            const double d = std::sqrt(ex * ex + ey * ey);
            row[x - x0] = float(std::max(zero, std::min(d + 0.5, half) - std::max(d - 0.5, -half)));
        }
    }
}

// blockCoverage for a band whose half-width runs from halfA at a to halfB at b, read at each
// pixel's nearest point of the segment: the styled strokes (width by depth, taper).
__attribute__((target_clones("avx2", "default"))) void blockCoverageVarying(double ax, double ay, double abx, double aby, double halfA,
                                                                            double halfB, double zero, double one, int x0, int x1,
                                                                            int y0, int y1, float* __restrict out) {
    const double lengthSquared = abx * abx + aby * aby;
    const bool along = lengthSquared > 0.0;
    const double change = halfB - halfA;
    for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5, dy = py - ay;
        float* __restrict row = out + std::size_t(y - y0) * std::size_t(x1 - x0 + 1);
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5;
            const double projection = ((px - ax) * abx + dy * aby) / lengthSquared;
            const double t = along ? std::clamp(projection, zero, one) : zero;
            const double ex = px - (ax + abx * t), ey = py - (ay + aby * t);
            const double d = std::sqrt(ex * ex + ey * ey);
            const double half = halfA + change * t;
            row[x - x0] = float(std::max(zero, std::min(d + 0.5, half) - std::max(d - 0.5, -half)));
        }
    }
}

// The cells of cell row j (between grid rows j and j + 1) with a crossing on any edge.
std::vector<int> activeCells(const LineGrid& grid, int j) {
    std::vector<int> cells;
    for (const EdgeCrossing& e : grid.across[std::size_t(j)]) cells.push_back(e.i);
    for (const EdgeCrossing& e : grid.across[std::size_t(j) + 1]) cells.push_back(e.i);
    for (const EdgeCrossing& e : grid.down[std::size_t(j)]) {
        if (e.i > 0) cells.push_back(e.i - 1);
        if (e.i + 1 < grid.width) cells.push_back(e.i);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    return cells;
}

// Which pixels a band can cover: beyond half its width plus half a pixel from the segment its
// coverage is zero. The margin is far wider than the rounding of distanceToSegment, so every pixel
// left out is one whose coverage computes to exactly zero.
constexpr double kReachMargin = 1e-6;

// Per pixel of a band of image rows: the strongest line so far and its priority (ties go to the
// higher priority, then to the first in the order cell row, cell, segment).
struct RowBand {
    std::vector<const Crossing*> owner;
    std::vector<int> priority;
    std::vector<float> strength;  // when the framebuffer keeps no plane
    std::vector<int> firstRow, lastRow;
    std::vector<float> span;  // one segment's coverage of the pixels it may reach
};

// The half-width at both ends of every segment, for styles whose width varies along a stroke:
// the segments of all cells, in the order the coverage meets them (cell row, cell, segment),
// chained into strokes (line_strokes.hpp). rowFirst[j]: cell row j's first segment.
struct StrokeWidths {
    std::vector<std::size_t> rowFirst;
    std::vector<double> halfA, halfB;
};

StrokeWidths strokeWidths(const LineGrid& grid, const LineFeatures& features, const std::vector<std::vector<int>>& active, int width,
                          int height) {
    StrokeWidths out;
    std::vector<StrokeSegment> segments;
    std::vector<const Crossing*> crossings;
    Segment cell[4];
    out.rowFirst.resize(active.size() + 1);
    for (std::size_t j = 0; j < active.size(); ++j) {
        out.rowFirst[j] = segments.size();
        for (const int i : active[j]) {
            const int n = cellSegments(grid, i, int(j), features, cell);
            for (int k = 0; k < n; ++k) segments.push_back({cell[k].a, cell[k].b}), crossings.push_back(cell[k].crossing);
        }
    }
    out.rowFirst[active.size()] = segments.size();
    // A stroke that leaves the frame ends in the outermost cells, within 1.5 grid spacings of
    // the border: the frame cuts it there, which is no end to taper.
    const StrokeChains chains = chainStrokes(segments, width, height, 1.5 / grid.quality + 1e-9);
    out.halfA.resize(segments.size());
    out.halfB.resize(segments.size());
    for (std::size_t s = 0; s < segments.size(); ++s) {
        const LineStyle& style = features.style(crossings[s]->owner);
        const double half = 0.5 * double(style.widthAt(crossings[s]->distance));
        // The taper: the width grows linearly over `taper` pixels from nothing at a free end.
        auto tapered = [&](double toEnd) { return style.taper > 0.0f ? half * std::min(1.0, toEnd / double(style.taper)) : half; };
        out.halfA[s] = tapered(chains.toEndA[s]);
        out.halfB[s] = tapered(chains.toEndB[s]);
    }
    return out;
}

}  // namespace

void drawLineCoverage(const LineGrid& grid, const LineFeatures& features, Framebuffer& fb, bool keepPlanes, bool coverAlpha,
                      const RenderOptions& options) {
    const int width = fb.width, height = fb.height;
    std::vector<std::vector<int>> active(std::size_t(std::max(0, grid.height - 1)));
    tbb::parallel_for(0, grid.height - 1, [&](int j) { active[std::size_t(j)] = activeCells(grid, j); });
    const double reach = 0.5 * double(features.widest()) + 0.5;  // beyond it no band covers a pixel
    const bool styled = features.anyStyledWidth();
    const StrokeWidths strokes = styled ? strokeWidths(grid, features, active, width, height) : StrokeWidths{};
    const double q = grid.quality;
    // The cell rows a pixel row looks at: those within the widest reach.
    auto firstRowOf = [&](int y) { return std::max(0, int(std::floor((y + 0.5 - reach) * q - 1.5))); };
    auto lastRowOf = [&](int y) { return std::min(grid.height - 2, int(std::ceil((y + 0.5 + reach) * q - 0.5))); };
    tbb::enumerable_thread_specific<RowBand> bands;
    // Bands of image rows: each cell row's segments are made once per band and each spreads its
    // coverage over the pixels it reaches, in the order a pixel-by-pixel scan would meet them, so
    // every pixel sees the same comparisons whatever the bands are.
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 16), [&](const tbb::blocked_range<int>& rows) {
        if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw LinesCancelled();
        const int y0 = rows.begin(), y1 = rows.end();
        const std::size_t count = std::size_t(y1 - y0) * std::size_t(width);
        RowBand& band = bands.local();
        band.owner.assign(count, nullptr);
        band.priority.resize(count);
        if (!keepPlanes) band.strength.assign(count, 0.0f);
        float* strength = keepPlanes ? &fb.lineStrength[std::size_t(y0) * std::size_t(width)] : band.strength.data();
        band.firstRow.resize(std::size_t(y1 - y0));
        band.lastRow.resize(std::size_t(y1 - y0));
        for (int y = y0; y < y1; ++y) band.firstRow[std::size_t(y - y0)] = firstRowOf(y), band.lastRow[std::size_t(y - y0)] = lastRowOf(y);
        Segment segments[4];
        for (int j = firstRowOf(y0); j <= lastRowOf(y1 - 1); ++j) {
            std::size_t next = styled ? strokes.rowFirst[std::size_t(j)] : 0;  // the segment's index in strokes
            for (const int i : active[std::size_t(j)]) {
                const int n = cellSegments(grid, i, j, features, segments);
                const int cellX0 = std::max(0, int(std::floor(grid.x(i) - reach - 0.5)));
                const int cellX1 = std::min(width - 1, int(std::ceil(grid.x(i + 1) + reach - 0.5)));
                for (int k = 0; k < n; ++k) {
                    const Segment& segment = segments[k];
                    const Crossing* c = segment.crossing;
                    const LineStyle& style = features.style(c->owner);
                    const std::size_t index = next++;
                    const double halfA = styled ? strokes.halfA[index] : 0.5 * double(style.width);
                    const double halfB = styled ? strokes.halfB[index] : halfA;
                    const int priority = style.priority;
                    const float weight = c->weight;  // 1 but for lines in reflections: bit for bit the coverage
                    const double half = std::max(halfA, halfB), r = half + 0.5 + kReachMargin;
                    const glm::dvec2 ab = segment.b - segment.a;
                    const int x0 = std::max(cellX0, int(std::floor(std::min(segment.a.x, segment.b.x) - r - 0.5)));
                    const int x1 = std::min(cellX1, int(std::ceil(std::max(segment.a.x, segment.b.x) + r - 0.5)));
                    const int rowLow = std::max(y0, int(std::floor(std::min(segment.a.y, segment.b.y) - r - 0.5)));
                    const int rowHigh = std::min(y1 - 1, int(std::ceil(std::max(segment.a.y, segment.b.y) + r - 0.5)));
                    if (x1 < x0 || rowHigh < rowLow) continue;
                    const std::size_t columns = std::size_t(x1 - x0 + 1);
                    band.span.resize(std::max(band.span.size(), columns * std::size_t(rowHigh - rowLow + 1)));
                    if (styled)
                        blockCoverageVarying(segment.a.x, segment.a.y, ab.x, ab.y, halfA, halfB, 0.0, 1.0, x0, x1, rowLow, rowHigh,
                                             band.span.data());
                    else
                        blockCoverage(segment.a.x, segment.a.y, ab.x, ab.y, half, 0.0, 1.0, x0, x1, rowLow, rowHigh, band.span.data());
                    for (int y = rowLow; y <= rowHigh; ++y) {
                        const std::size_t rowIndex = std::size_t(y - y0);
                        if (j < band.firstRow[rowIndex] || j > band.lastRow[rowIndex]) continue;
                        const float* coverage = band.span.data() + std::size_t(y - rowLow) * columns;
                        float* rowStrength = strength + rowIndex * std::size_t(width);
                        const Crossing** owner = band.owner.data() + rowIndex * std::size_t(width);
                        int* held = band.priority.data() + rowIndex * std::size_t(width);
                        for (int x = x0; x <= x1; ++x) {
                            // Branch-free: most pixels a band reaches are covered, and at random.
                            // A zero coverage never wins (a held line has a positive one).
                            const float s = coverage[x - x0] * weight, old = rowStrength[x];
                            const bool wins = s > old || (s == old && owner[x] != nullptr && priority > held[x]);
                            rowStrength[x] = wins ? s : old;
                            owner[x] = wins ? c : owner[x];
                            held[x] = wins ? priority : held[x];
                        }
                    }
                }
            }
        }
        for (int y = y0; y < y1; ++y) {
            const float* rowStrength = strength + std::size_t(y - y0) * std::size_t(width);
            const Crossing* const* owner = band.owner.data() + std::size_t(y - y0) * std::size_t(width);
            for (int x = 0; x < width; ++x) {
                const Crossing* c = owner[x];
                if (!c) continue;
                const std::size_t k = std::size_t(y) * std::size_t(width) + std::size_t(x);
                if (keepPlanes) fb.lineKind[k] = c->kind;
                const glm::vec3 ink = features.style(c->owner).color;
                glm::vec4& colour = fb.color[k];
                // Over a transparent background (alpha output) the ink covers its share of the pixel
                // too: the "over" operator on premultiplied colour.
                const float alpha = coverAlpha ? glm::mix(colour.a, 1.0f, rowStrength[x]) : colour.a;
                colour = glm::vec4(glm::mix(glm::vec3(colour), ink, rowStrength[x]), alpha);
            }
        }
    });
}

}  // namespace celray
