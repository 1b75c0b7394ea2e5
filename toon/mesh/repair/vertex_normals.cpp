#include "toon/mesh/repair/vertex_normals.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/triangle_buckets.hpp"

namespace celray {

glm::vec3 faceNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 n = glm::cross(p2 - p1, p0 - p1);
    const float len = std::sqrt(glm::dot(n, n));
    // Float's squared length overflows for edges above about 1e9 and loses its digits to
    // underflow below about 1e-9; such triangles (and only those, so every other normal keeps its
    // bits) take the same cross product in double, where differences of floats are exact.
    if (len > 1e-30f && std::isfinite(len)) return n / len;
    const glm::dvec3 a(p0), b(p1), c(p2);
    const glm::dvec3 exact = glm::cross(c - b, a - b);
    const double exactLength = glm::length(exact);
    return exactLength > 0.0 && std::isfinite(exactLength) ? glm::vec3(exact / exactLength) : glm::vec3(0.0f);
}

namespace {

// Each vertex sums the unit normals of its faces in increasing triangle order, which is the order
// a serial scatter over the triangles adds them in: the sums are bit for bit those of the serial
// loop, whatever the thread count. The faces of each vertex come from a stable counting sort run
// in parallel (triangle_buckets.hpp), after which every vertex is summed independently, in parallel.
template <typename Offset>
void sumFaceNormals(const std::vector<glm::vec3>& faces, const std::vector<glm::uvec3>& triangles,
                    std::vector<glm::vec3>& normals) {
    const std::size_t vertexCount = normals.size();
    const TriangleBuckets<Offset, std::uint32_t> incident = fileTriangleEntries<Offset, std::uint32_t>(
        vertexCount, triangles, [](const glm::uvec3& t, int corner) { return std::size_t(t[corner]); },
        [](const glm::uvec3&, std::size_t i, int) { return std::uint32_t(i); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, 1 << 12), [&](const auto& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            glm::vec3 sum(0.0f);
            for (const std::uint32_t* f = incident.begin(v); f != incident.end(v); ++f) sum += faces[*f];
            const float len = std::sqrt(glm::dot(sum, sum));
            normals[v] = len != 0.0f ? sum / len : sum;
        }
    });
}

}  // namespace

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles) {
    std::vector<glm::vec3> faces;
    resizeOnHugePages(faces, triangles.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            faces[i] = faceNormal(positions[t.x], positions[t.y], positions[t.z]);
        }
    });
    std::vector<glm::vec3> normals;
    resizeOnHugePages(normals, positions.size());  // zeroed
    if (3 * triangles.size() <= std::numeric_limits<std::uint32_t>::max())
        sumFaceNormals<std::uint32_t>(faces, triangles, normals);
    else
        sumFaceNormals<std::size_t>(faces, triangles, normals);
    return normals;
}

std::vector<glm::vec3> computePositionNormals(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                                              const std::vector<std::uint32_t>& positionOfVertex) {
    std::vector<glm::uvec3> byPosition(triangles.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            byPosition[i] = glm::uvec3(positionOfVertex[t.x], positionOfVertex[t.y], positionOfVertex[t.z]);
        }
    });
    const std::vector<glm::vec3> atPosition = computeVertexNormals(positions, byPosition);
    std::vector<glm::vec3> normals(positions.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) normals[v] = atPosition[positionOfVertex[v]];
    });
    return normals;
}

}  // namespace celray
