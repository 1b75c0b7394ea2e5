#include "tracer/embree/lines/short_strokes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace celray {

namespace {

// Union-find over the crossings, by their index in the grid's rows (across rows, then down rows).
class Strokes {
public:
    explicit Strokes(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
    std::size_t root(std::size_t k) {
        while (parent_[k] != k) k = parent_[k] = parent_[parent_[k]];
        return k;
    }
    void join(std::size_t a, std::size_t b) {
        a = root(a), b = root(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);  // by index: the same forest whatever the order
    }

private:
    std::vector<std::size_t> parent_;
};

struct CellCrossing {
    std::size_t id;
    glm::dvec2 p;
    Crossing* crossing;
};

// The index of the crossing at grid edge i of `row` (row's first index `base`), or none.
bool crossingAt(CrossingRow& row, std::size_t base, int i, std::size_t& id, Crossing*& crossing) {
    const auto it = std::lower_bound(row.begin(), row.end(), i, [](const EdgeCrossing& e, int v) { return e.i < v; });
    if (it == row.end() || it->i != i) return false;
    id = base + std::size_t(it - row.begin());
    crossing = &it->crossing;
    return true;
}

}  // namespace

std::size_t dropShortStrokes(LineGrid& grid, const LineFeatures& features) {
    bool anyMinimum = false;
    for (std::uint32_t id = 0; id < features.styleCount(); ++id)
        anyMinimum |= features.style(id).enabled && features.style(id).minLength > 0.0f;
    if (!anyMinimum || grid.height < 2) return 0;
    const std::size_t rows = std::size_t(grid.height);
    std::vector<std::size_t> acrossBase(rows + 1, 0), downBase(rows + 1, 0);
    for (std::size_t j = 0; j < rows; ++j) acrossBase[j + 1] = acrossBase[j] + grid.across[j].size();
    downBase[0] = acrossBase[rows];
    for (std::size_t j = 0; j < rows; ++j) downBase[j + 1] = downBase[j] + grid.down[j].size();
    const std::size_t total = downBase[rows];
    if (total == 0) return 0;
    Strokes strokes(total);
    std::vector<double> length(total, 0.0);  // each crossing's share of its cells' segments
    std::vector<int> cells;
    for (int j = 0; j + 1 < grid.height; ++j) {
        const std::size_t r = std::size_t(j);
        cells.clear();
        for (const EdgeCrossing& e : grid.across[r]) cells.push_back(e.i);
        for (const EdgeCrossing& e : grid.across[r + 1]) cells.push_back(e.i);
        for (const EdgeCrossing& e : grid.down[r]) {
            if (e.i > 0) cells.push_back(e.i - 1);
            if (e.i + 1 < grid.width) cells.push_back(e.i);
        }
        std::sort(cells.begin(), cells.end());
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        for (const int i : cells) {
            // The cell's crossings in line_coverage.cpp's order: top, right, bottom, left.
            CellCrossing points[4];
            int n = 0;
            std::size_t id;
            Crossing* c;
            if (crossingAt(grid.across[r], acrossBase[r], i, id, c)) points[n++] = {id, {grid.x(i + double(c->t)), grid.y(j)}, c};
            if (crossingAt(grid.down[r], downBase[r], i + 1, id, c)) points[n++] = {id, {grid.x(i + 1), grid.y(j + double(c->t))}, c};
            if (crossingAt(grid.across[r + 1], acrossBase[r + 1], i, id, c)) points[n++] = {id, {grid.x(i + double(c->t)), grid.y(j + 1)}, c};
            if (crossingAt(grid.down[r], downBase[r], i, id, c)) points[n++] = {id, {grid.x(i), grid.y(j + double(c->t))}, c};
            if (n < 2) continue;  // a line's end: no length
            glm::dvec2 centre(0.0);
            for (int k = 0; k < n; ++k) centre += points[k].p;
            centre /= double(n);
            for (int k = 0; k < n; ++k) {
                // Two crossings make one segment, half of it each; more, each its spoke to the centre.
                length[points[k].id] += n == 2 ? 0.5 * glm::length(points[1].p - points[0].p) : glm::length(points[k].p - centre);
                if (k > 0) strokes.join(points[0].id, points[k].id);
            }
        }
    }
    std::vector<double> strokeLength(total, 0.0);
    for (std::size_t k = 0; k < total; ++k) strokeLength[strokes.root(k)] += length[k];
    std::size_t dropped = 0;
    auto mark = [&](CrossingRow& row, std::size_t base) {
        for (std::size_t k = 0; k < row.size(); ++k) {
            Crossing& c = row[k].crossing;
            const double minimum = double(features.style(c.owner).minLength);
            if (strokeLength[strokes.root(base + k)] < minimum) c.dropped = true, ++dropped;
        }
    };
    for (std::size_t j = 0; j < rows; ++j) mark(grid.across[j], acrossBase[j]), mark(grid.down[j], downBase[j]);
    return dropped;
}

}  // namespace celray
