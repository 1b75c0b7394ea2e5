#include "toon/mesh/repair/mesh_topology.hpp"

#include "toon/mesh/repair/edge_buckets.hpp"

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

// Edges are filed by their smaller vertex (edge_buckets.hpp); runs of equal larger vertex in a
// bucket are the uses of one edge. The counts are integers, so the parallel sum does not depend on
// the thread count.
template <typename Offset>
EdgeCounts countEdgeUses(std::size_t vertexCount, const std::vector<glm::uvec3>& triangles) {
    const EdgeBuckets<Offset, std::uint32_t> buckets = fileEdgesByLowerVertex<Offset, std::uint32_t>(
        vertexCount, triangles, [](std::uint32_t, std::uint32_t high, std::size_t, int) { return high; });
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, vertexCount, 1 << 12), EdgeCounts{},
        [&](const tbb::blocked_range<std::size_t>& range, EdgeCounts counts) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                std::uint32_t* first = buckets.begin(v);
                std::uint32_t* last = buckets.end(v);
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
    const std::size_t vertexCount = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), positions.size(),
        [&](const tbb::blocked_range<std::size_t>& range, std::size_t count) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3& t = triangles[i];
                count = std::max<std::size_t>(count, std::size_t(std::max({t.x, t.y, t.z})) + 1);
            }
            return count;
        },
        [](std::size_t a, std::size_t b) { return std::max(a, b); });
    const EdgeCounts counts = 3 * triangles.size() <= std::numeric_limits<std::uint32_t>::max()
                                  ? countEdgeUses<std::uint32_t>(vertexCount, triangles)
                                  : countEdgeUses<std::size_t>(vertexCount, triangles);
    summary.boundaryEdges = counts.boundary;
    summary.nonManifoldEdges = counts.nonManifold;
    summary.closed = !triangles.empty() && summary.boundaryEdges == 0 && summary.nonManifoldEdges == 0;

    summary.signedVolume = signedVolume(positions, triangles);
    return summary;
}

double signedVolume(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
    // Fixed-size chunks reduced in order keep the sum independent of the thread count.
    return tbb::parallel_deterministic_reduce(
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
}

double normalWindingAgreement(const TriangleMesh& mesh) {
    // Summed like signedVolume: fixed chunks reduced in order, the same bits for any thread count.
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 1 << 14), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double agreement) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                const glm::vec3 p0 = mesh.positions[t.x], p1 = mesh.positions[t.y], p2 = mesh.positions[t.z];
                const glm::vec3 areaNormal = glm::cross(p1 - p0, p2 - p0);
                const glm::vec3 n = mesh.normals[t.x] + mesh.normals[t.y] + mesh.normals[t.z];
                agreement += double(glm::dot(areaNormal, n));
            }
            return agreement;
        },
        [](double a, double b) { return a + b; });
}

}  // namespace celray
