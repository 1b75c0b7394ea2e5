#include "toon/mesh/repair/normal_smoothing.hpp"

#include <cmath>
#include <cstdint>

#include <tbb/parallel_for.h>

namespace celray {

void smoothShadingNormals(std::vector<glm::vec3>& normals, const std::vector<glm::uvec3>& triangles, int steps) {
    if (steps <= 0 || normals.empty()) return;
    const std::size_t vertices = normals.size();
    // The triangles around each vertex, in triangle order (a counting sort): each vertex's sum
    // then runs in that order, whatever thread makes it.
    std::vector<std::uint32_t> first(vertices + 1, 0);
    for (const glm::uvec3& t : triangles)
        for (int c = 0; c < 3; ++c) ++first[t[c] + 1];
    for (std::size_t v = 0; v < vertices; ++v) first[v + 1] += first[v];
    std::vector<std::uint32_t> around(first[vertices]);
    std::vector<std::uint32_t> filled(first.begin(), first.end() - 1);
    for (std::size_t k = 0; k < triangles.size(); ++k)
        for (int c = 0; c < 3; ++c) around[filled[triangles[k][c]]++] = std::uint32_t(k);
    std::vector<glm::vec3> next(vertices);
    for (int step = 0; step < steps; ++step) {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertices, 1 << 12), [&](const tbb::blocked_range<std::size_t>& range) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                glm::dvec3 sum(normals[v]);
                for (std::uint32_t k = first[v]; k < first[v + 1]; ++k) {
                    const glm::uvec3& t = triangles[around[k]];
                    sum += glm::dvec3(normals[t.x]) + glm::dvec3(normals[t.y]) + glm::dvec3(normals[t.z]);
                }
                const double length = std::sqrt(glm::dot(sum, sum));
                // Normals that cancel (a vertex on a fold of zero thickness) keep the last step's.
                next[v] = length > 1e-12 && std::isfinite(length) ? glm::vec3(sum / length) : normals[v];
            }
        });
        normals.swap(next);
    }
}

}  // namespace celray
