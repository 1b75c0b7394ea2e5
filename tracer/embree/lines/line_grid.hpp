#pragma once
// Private to tracer/embree: the grid the feature-line pass searches (feature_lines.hpp) and the
// crossings it finds on the grid's edges, which line_coverage.hpp turns into pixel coverage.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include <celray/lines.hpp>
#include "toon/base/default_init_allocator.hpp"
#include "toon/image/framebuffer.hpp"

namespace celray {

struct Crossing {
    float t = -1.0f;  // where along the grid edge, 0-1; negative: no line crosses it
    std::uint8_t kind = kLineNone;
    std::uint32_t owner = kNoHit;  // the style that draws it (LineFeatures::style)
    float distance = 0.0f;  // the owner's surface from the eye, when its style's width follows the depth
    bool dropped = false;  // on a stroke shorter than its style's minLength (short_strokes.hpp)
    float weight = 1.0f;  // the ink's share: a reflected line's path's (reflected_lines.hpp), else 1
};

// A point of the second grid, of lines seen in mirrors and glass (reflected_lines.hpp): the path's
// key (0: the point sees no mirror or glass), the last ray of the path from the virtual eye (unit
// direction, world space), and the share of the colour the path brings. Trivial, so that its
// plane's pages are first touched by the parallel loop that writes it (LinePath{} is all zeros).
struct LinePath {
    std::uint64_t key;
    glm::vec3 origin, direction;
    float weight;
};

// A crossing on the grid edge from point (i, j) to (i + 1, j) ("across") or to (i, j + 1) ("down").
struct EdgeCrossing {
    int i;
    Crossing crossing;
};
using CrossingRow = std::vector<EdgeCrossing>;  // sorted by i

struct LineGrid {
    int width = 0, height = 0, quality = 1;
    // The hit per grid point: the framebuffer's lineHits at quality 1, traced into `traced`
    // otherwise.
    const LineHit* hits = nullptr;
    std::vector<LineHit> traced;
    // Per point, in the second grid only (empty: the camera's rays): each point's path and its end's hit.
    std::vector<LinePath, DefaultInitAllocator<LinePath>> paths;
    std::vector<LineHit, DefaultInitAllocator<LineHit>> ends;
    std::vector<CrossingRow> across, down;  // per grid row
    double x(double i) const { return (i + 0.5) / quality; }  // grid coordinate -> pixel units
    double y(double j) const { return (j + 0.5) / quality; }
    std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(width) + std::size_t(i); }
    std::uint32_t objectAt(std::size_t k) const { return hits[k].object; }
    std::uint32_t primitiveAt(std::size_t k) const { return hits[k].primitive; }
};

inline const Crossing* findCrossing(const CrossingRow& row, int i) {
    const auto it = std::lower_bound(row.begin(), row.end(), i, [](const EdgeCrossing& e, int v) { return e.i < v; });
    return it != row.end() && it->i == i ? &it->crossing : nullptr;
}

}  // namespace celray
