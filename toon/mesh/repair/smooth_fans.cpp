#include "toon/mesh/repair/smooth_fans.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/smooth_ring.hpp"
#include "toon/mesh/repair/triangle_buckets.hpp"

// The OpenMesh builder (smooth_fans_openmesh.cpp) adds the faces one by one, which is serial and
// walks memory at random: 0.8 s at 1M triangles and 150 s at 10M, against 0.04 s for the plain
// vertex normals. This builder reads the same surface from the welded corners filed by vertex (a
// parallel counting sort) and walks each vertex's ring on its own, in parallel. It takes only the
// surfaces where it can tell what OpenMesh would build: each welded vertex is one fan of faces
// wound alike (a disc or, at a border, a half disc), so OpenMesh joins every face; anything else
// goes to OpenMesh. Each ring is walked and summed as smooth_ring.hpp says.

namespace celray {

bool smoothFansInParallel(const SmoothFanInput& in, SmoothFans& out) {
    const std::vector<glm::uvec3>& triangles = in.triangles;
    const std::size_t triangleCount = triangles.size();
    if (3 * triangleCount >= std::numeric_limits<std::uint32_t>::max()) return false;
    // Positions that were distinct already (a mesh welded before) are their own welded vertices.
    const bool alreadyWelded = in.weldedCount == in.positions.size();
    std::vector<glm::uvec3> weldedCopy;
    if (!alreadyWelded) {
        resizeOnHugePages(weldedCopy, triangleCount);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = triangles[i];
                weldedCopy[i] = glm::uvec3(in.welded[t.x], in.welded[t.y], in.welded[t.z]);
            }
        });
    }
    const std::vector<glm::uvec3>& welded = alreadyWelded ? triangles : weldedCopy;
    // Each welded vertex's corners, in triangle order: its last is in the face that closed its ring.
    TriangleBuckets<std::uint32_t, std::uint32_t> corners = fileTriangleEntries<std::uint32_t, std::uint32_t>(
        in.weldedCount, welded, [](const glm::uvec3& t, int corner) { return std::size_t(t[corner]); },
        [](const glm::uvec3&, std::size_t i, int corner) { return std::uint32_t(3 * i + std::size_t(corner)); });

    // Every corner is in one fan and written below: no zero fill (36 MB at 1M triangles).
    out.cornerNormals.reset(new glm::vec3[3 * triangleCount]);
    adviseHugePages(out.cornerNormals.get(), 3 * triangleCount * sizeof(glm::vec3));
    out.isolatedFaces = 0;
    const double cosLimit = std::cos(in.limit);
    std::atomic<bool> manifold{true};
    std::atomic<std::size_t> sharpEdges{0};
    tbb::enumerable_thread_specific<SmoothRing> rings;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, in.weldedCount, 1 << 12), [&](const auto& range) {
        if (!manifold.load(std::memory_order_relaxed)) return;
        SmoothRing& ring = rings.local();
        std::size_t sharp = 0;
        for (std::size_t vertex = range.begin(); vertex != range.end(); ++vertex) {
            const std::uint32_t v = std::uint32_t(vertex);
            const std::uint32_t* first = corners.begin(vertex);
            const int n = int(corners.end(vertex) - first);
            if (n == 0) continue;  // a position no triangle uses
            const SmoothRingCorners at{v, first, n, in.positions, triangles, in.limit, cosLimit};
            gatherSmoothRing(ring, at, welded);
            ring.faces.resize(std::size_t(n));
            for (int j = 0; j < n; ++j) ring.faces[std::size_t(j)] = in.faceNormals[first[j] / 3];
            if (!smoothRingNormals(ring, at, sharp)) {
                manifold.store(false, std::memory_order_relaxed);
                return;
            }
            for (int j = 0; j < n; ++j) out.cornerNormals[first[j]] = ring.normals[std::size_t(j)];
        }
        sharpEdges.fetch_add(sharp, std::memory_order_relaxed);
    });
    out.sharpEdges = sharpEdges.load();
    if (alreadyWelded) out.cornersOfVertex = std::move(corners);  // the split files the same corners
    return manifold.load();
}

}  // namespace celray
