#include "tracer/scene/vertex_normals.hpp"

#include <cmath>

#include <tbb/parallel_for.h>

namespace celray {

glm::vec3 faceNormal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    const glm::vec3 n = glm::cross(p2 - p1, p0 - p1);
    const float len = std::sqrt(glm::dot(n, n));
    return len != 0.0f ? n / len : n;
}

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<glm::uvec3>& triangles) {
    std::vector<glm::vec3> faces(triangles.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangles.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            faces[i] = faceNormal(positions[t.x], positions[t.y], positions[t.z]);
        }
    });
    // The scatter stays serial: a fixed summation order keeps normals identical for any thread count.
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const glm::uvec3 t = triangles[i];
        normals[t.x] += faces[i];
        normals[t.y] += faces[i];
        normals[t.z] += faces[i];
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, normals.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const float len = std::sqrt(glm::dot(normals[i], normals[i]));
            if (len != 0.0f) normals[i] /= len;
        }
    });
    return normals;
}

}  // namespace celray
