#pragma once
// Passes over a scene's world-space geometry for the framing: every vertex as the tracer places it,
// glm::vec3(model * vec4(p, 1)) in float, then widened to double. The work is cut into fixed chunks
// that run in parallel; each chunk folds into its own partial result and the partials are combined
// in chunk order, so even a floating-point sum is the same for any thread count (an image must not
// depend on it).
#include <algorithm>
#include <cstddef>
#include <vector>

#include <tbb/parallel_for.h>

#include <celray/scene.hpp>

namespace celray::world {

struct Chunk {
    std::size_t object, begin, end;
};

inline std::vector<Chunk> chunks(const Scene& scene, bool triangles) {
    constexpr std::size_t kChunk = std::size_t(1) << 15;
    std::vector<Chunk> out;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (!scene.objects[i].mesh) continue;
        const TriangleMesh& mesh = *scene.objects[i].mesh;
        const std::size_t count = triangles ? mesh.triangleCount() : mesh.vertexCount();
        for (std::size_t begin = 0; begin < count; begin += kChunk) out.push_back({i, begin, std::min(count, begin + kChunk)});
    }
    return out;
}

inline glm::dvec3 worldPoint(const SceneObject& object, std::size_t vertex) {
    return glm::dvec3(glm::vec3(object.model * glm::vec4(object.mesh->positions[vertex], 1.0f)));
}

// fold(T& partial, const glm::dvec3& point) per vertex; combine(T& into, const T& partial).
template <class T, class Fold, class Combine>
T foldVertices(const Scene& scene, const T& identity, Fold fold, Combine combine) {
    const std::vector<Chunk> parts = chunks(scene, false);
    std::vector<T> partial(parts.size(), identity);
    tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t c) {
        const SceneObject& object = scene.objects[parts[c].object];
        for (std::size_t v = parts[c].begin; v < parts[c].end; ++v) fold(partial[c], worldPoint(object, v));
    });
    T result = identity;
    for (const T& p : partial) combine(result, p);
    return result;
}

// fold(T& partial, a, b, c) per triangle, corners in world space.
template <class T, class Fold, class Combine>
T foldTriangles(const Scene& scene, const T& identity, Fold fold, Combine combine) {
    const std::vector<Chunk> parts = chunks(scene, true);
    std::vector<T> partial(parts.size(), identity);
    tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t c) {
        const SceneObject& object = scene.objects[parts[c].object];
        for (std::size_t t = parts[c].begin; t < parts[c].end; ++t) {
            const glm::uvec3 tri = object.mesh->triangles[t];
            fold(partial[c], worldPoint(object, tri.x), worldPoint(object, tri.y), worldPoint(object, tri.z));
        }
    });
    T result = identity;
    for (const T& p : partial) combine(result, p);
    return result;
}

}  // namespace celray::world
