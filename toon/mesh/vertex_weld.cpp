#include "toon/mesh/vertex_weld.hpp"

#include <numeric>

#include <tbb/parallel_sort.h>

namespace celray {

WeldedVertices weldByPosition(const std::vector<glm::vec3>& positions) {
    const std::size_t n = positions.size();
    // Sorting by position, ties by index, is a total order: the parallel sort gives one result,
    // and each run of equal positions starts at its smallest index.
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        const glm::vec3& p = positions[a];
        const glm::vec3& q = positions[b];
        if (p.x != q.x) return p.x < q.x;
        if (p.y != q.y) return p.y < q.y;
        if (p.z != q.z) return p.z < q.z;
        return a < b;
    });
    std::vector<std::uint32_t> first(n);
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j < n && positions[order[j]] == positions[order[i]]) first[order[j++]] = order[i];
        i = j;
    }
    WeldedVertices welded;
    welded.index.resize(n);
    // A vertex's first occurrence is at or before it, so its entry is known when it is reached.
    for (std::size_t v = 0; v < n; ++v) {
        if (first[v] == v) {
            welded.index[v] = std::uint32_t(welded.positions.size());
            welded.positions.push_back(positions[v]);
        } else {
            welded.index[v] = welded.index[first[v]];
        }
    }
    return welded;
}

}  // namespace celray
