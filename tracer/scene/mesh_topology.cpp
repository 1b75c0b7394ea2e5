#include "tracer/scene/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>

#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

namespace celray {

TopologySummary summarizeTopology(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
    TopologySummary summary;
    std::vector<std::uint64_t> edges;
    edges.reserve(triangles.size() * 3);
    for (const glm::uvec3& t : triangles) {
        const std::uint32_t v[3] = {t.x, t.y, t.z};
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t a = std::min(v[k], v[(k + 1) % 3]);
            const std::uint64_t b = std::max(v[k], v[(k + 1) % 3]);
            edges.push_back((a << 32) | b);
        }
    }
    tbb::parallel_sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        const std::size_t uses = j - i;
        if (uses == 1) ++summary.boundaryEdges;
        if (uses > 2) ++summary.nonManifoldEdges;
        i = j;
    }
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
