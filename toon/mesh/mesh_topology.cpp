#include "toon/mesh/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace celray {

namespace {

struct EdgeCounts {
    std::size_t boundary = 0, nonManifold = 0;
};

// Each edge (a, b), a < b, is filed under a: a counting sort by the smaller vertex, in two linear
// passes, instead of sorting all 3T edge keys. A vertex's list is short (its valence, about six),
// so it is sorted in place and runs of equal b are the uses of one edge. The counts are integers,
// so the parallel sum does not depend on the thread count.
template <typename Offset>
EdgeCounts countEdgeUses(std::size_t vertexCount, const std::vector<glm::uvec3>& triangles) {
    std::vector<Offset> start(vertexCount + 1, 0);
    for (const glm::uvec3& t : triangles) {
        ++start[std::min(t.x, t.y) + 1];
        ++start[std::min(t.y, t.z) + 1];
        ++start[std::min(t.z, t.x) + 1];
    }
    for (std::size_t v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
    // Every slot is written below: no zero fill (it would touch 12 bytes a triangle twice).
    const std::unique_ptr<std::uint32_t[]> other(new std::uint32_t[std::size_t(start[vertexCount])]);
    {
        std::vector<Offset> next(start.begin(), start.end() - 1);
        auto file = [&](std::uint32_t a, std::uint32_t b) {
            const std::uint32_t low = std::min(a, b), high = std::max(a, b);
            other[std::size_t(next[low]++)] = high;
        };
        for (const glm::uvec3& t : triangles) {
            file(t.x, t.y);
            file(t.y, t.z);
            file(t.z, t.x);
        }
    }
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, vertexCount, 1 << 12), EdgeCounts{},
        [&](const tbb::blocked_range<std::size_t>& range, EdgeCounts counts) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                std::uint32_t* first = other.get() + std::size_t(start[v]);
                std::uint32_t* last = other.get() + std::size_t(start[v + 1]);
                std::sort(first, last);
                for (std::uint32_t* i = first; i != last;) {
                    std::uint32_t* j = i;
                    while (j != last && *j == *i) ++j;
                    const std::size_t uses = std::size_t(j - i);
                    if (uses == 1) ++counts.boundary;
                    if (uses > 2) ++counts.nonManifold;
                    i = j;
                }
            }
            return counts;
        },
        [](EdgeCounts a, const EdgeCounts& b) {
            a.boundary += b.boundary;
            a.nonManifold += b.nonManifold;
            return a;
        });
}

}  // namespace

TopologySummary summarizeTopology(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
    TopologySummary summary;
    // Indices past the vertex array would be filed out of bounds; the loader never passes them.
    std::size_t vertexCount = positions.size();
    for (const glm::uvec3& t : triangles) vertexCount = std::max<std::size_t>(vertexCount, std::size_t(std::max({t.x, t.y, t.z})) + 1);
    const EdgeCounts counts = 3 * triangles.size() <= std::numeric_limits<std::uint32_t>::max()
                                  ? countEdgeUses<std::uint32_t>(vertexCount, triangles)
                                  : countEdgeUses<std::size_t>(vertexCount, triangles);
    summary.boundaryEdges = counts.boundary;
    summary.nonManifoldEdges = counts.nonManifold;
    summary.closed = !triangles.empty() && summary.boundaryEdges == 0 && summary.nonManifoldEdges == 0;

    // Fixed-size chunks reduced in order keep the sum independent of the thread count.
    summary.signedVolume = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double sum) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::dvec3 p0(positions[triangles[i].x]);
                const glm::dvec3 p1(positions[triangles[i].y]);
                const glm::dvec3 p2(positions[triangles[i].z]);
                sum += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
            }
            return sum;
        },
        [](double a, double b) { return a + b; });
    return summary;
}

double normalWindingAgreement(const TriangleMesh& mesh) {
    double agreement = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 p0 = mesh.positions[t.x], p1 = mesh.positions[t.y], p2 = mesh.positions[t.z];
        const glm::vec3 areaNormal = glm::cross(p1 - p0, p2 - p0);
        const glm::vec3 n = mesh.normals[t.x] + mesh.normals[t.y] + mesh.normals[t.z];
        agreement += double(glm::dot(areaNormal, n));
    }
    return agreement;
}

}  // namespace celray
