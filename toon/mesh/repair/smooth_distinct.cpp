#include "toon/mesh/repair/smooth_distinct.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/smooth_ring.hpp"
#include "toon/mesh/repair/triangle_buckets.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"

// The split's rule (smooth_normals.cpp): each vertex becomes one vertex per distinct normal among
// its corners, numbered in the order of their first corners, the vertices in their order. The
// normals a vertex keeps are numbered in its own ring walk; the first stays in a per-vertex array
// (the result itself where nothing splits), the others and the corners that use them go to lists
// kept per fixed block of vertices, so what is written, and where, depends on no thread count.
// The face normals are made once, in parallel, into an array: making them again in each ring
// (three times per face) measured 5 % slower at 1M triangles.

namespace celray {

namespace {

constexpr std::size_t kBlock = std::size_t(1) << 12;

struct BlockSplits {
    std::vector<glm::vec3> normals;                            // each split vertex's second and later normals, in order
    std::vector<std::pair<std::uint32_t, std::uint32_t>> slots;  // (corner, its copy above the first), copies > 0 only
};

}  // namespace

bool autoSmoothDistinctPositions(MeshArrays& arrays, double limitRadians, AutoSmoothResult& result) {
    const std::vector<glm::vec3>& positions = arrays.positions;
    std::vector<glm::uvec3>& triangles = arrays.triangles;
    const std::size_t vertexCount = positions.size(), triangleCount = triangles.size();
    if (3 * triangleCount >= std::numeric_limits<std::uint32_t>::max() || vertexCount >= std::numeric_limits<std::uint32_t>::max())
        return false;
    // Each vertex's corners in triangle order: its last is in the face that closed its ring.
    const TriangleBuckets<std::uint32_t, std::uint32_t> corners = fileTriangleEntries<std::uint32_t, std::uint32_t>(
        vertexCount, triangles, [](const glm::uvec3& t, int corner) { return std::size_t(t[corner]); },
        [](const glm::uvec3&, std::size_t i, int corner) { return std::uint32_t(3 * i + std::size_t(corner)); });

    std::vector<glm::vec3> faceNormals;
    resizeOnHugePages(faceNormals, triangleCount);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            faceNormals[i] = faceNormal(positions[t.x], positions[t.y], positions[t.z]);
        }
    });
    std::vector<glm::vec3> firstNormal;
    resizeOnHugePages(firstNormal, vertexCount);
    std::vector<std::uint32_t> copies;  // per vertex, its copies after the split (0: no triangle uses it)
    resizeOnHugePages(copies, vertexCount);
    const std::size_t blocks = (vertexCount + kBlock - 1) / kBlock;
    std::vector<BlockSplits> splits(blocks);
    const double cosLimit = std::cos(limitRadians);
    std::atomic<bool> manifold{true};
    std::atomic<std::size_t> sharpEdges{0};
    std::atomic<bool> anySplit{false};
    tbb::enumerable_thread_specific<SmoothRing> rings;
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        if (!manifold.load(std::memory_order_relaxed)) return;
        SmoothRing& ring = rings.local();
        BlockSplits& split = splits[b];
        std::size_t sharp = 0;
        bool splitHere = false;
        for (std::size_t vertex = b * kBlock; vertex != std::min(vertexCount, (b + 1) * kBlock); ++vertex) {
            const std::uint32_t* first = corners.begin(vertex);
            const int n = int(corners.end(vertex) - first);
            copies[vertex] = 0;
            if (n == 0) {  // a position no triangle uses: dropped by the split
                splitHere = true;
                continue;
            }
            const SmoothRingCorners at{std::uint32_t(vertex), first, n, positions, triangles, limitRadians, cosLimit};
            gatherSmoothRing(ring, at, triangles);
            ring.faces.resize(std::size_t(n));
            for (int j = 0; j < n; ++j) ring.faces[std::size_t(j)] = faceNormals[first[j] / 3];
            if (!smoothRingNormals(ring, at, sharp)) {
                manifold.store(false, std::memory_order_relaxed);
                return;
            }
            // The distinct normals in corner order; the first corner's is the vertex's first copy.
            const glm::vec3* normals = ring.normals.data();
            firstNormal[vertex] = normals[0];
            const std::size_t listed = split.normals.size();
            std::uint32_t distinct = 1;
            for (int j = 1; j < n; ++j) {
                if (normals[j] == normals[0]) continue;
                std::uint32_t copy = 1;
                while (copy < distinct && split.normals[listed + copy - 1] != normals[j]) ++copy;
                if (copy == distinct) {
                    split.normals.push_back(normals[j]);
                    ++distinct;
                }
                split.slots.emplace_back(first[j], copy);
            }
            copies[vertex] = distinct;
            splitHere |= distinct != 1;
        }
        sharpEdges.fetch_add(sharp, std::memory_order_relaxed);
        if (splitHere) anySplit.store(true, std::memory_order_relaxed);
    });
    if (!manifold.load()) return false;
    result.sharpEdges = sharpEdges.load();
    result.isolatedFaces = 0;
    result.addedVertices = 0;
    if (!anySplit.load()) {  // one normal per vertex: the vertices and triangles stay as they are
        arrays.normals = std::move(firstNormal);
        return true;
    }

    // Each vertex's first copy in the output: the copies before it (integers, serial: exact).
    std::vector<std::uint32_t>& startOf = copies;  // becomes, in place, the first copy of each vertex
    std::size_t outCount = 0;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::uint32_t here = copies[v];
        startOf[v] = std::uint32_t(outCount);
        outCount += here;
    }
    // A vertex no triangle uses starts where the next one does and owns nothing there.
    std::vector<glm::vec3> outPositions, outNormals;
    std::vector<glm::vec2> outTexcoords;
    resizeOnHugePages(outPositions, outCount);
    resizeOnHugePages(outNormals, outCount);
    resizeOnHugePages(outTexcoords, arrays.texcoords.empty() ? 0 : outCount);
    auto copiesOf = [&](std::size_t v) { return (v + 1 < vertexCount ? std::size_t(startOf[v + 1]) : outCount) - startOf[v]; };
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::size_t extra = 0;
        for (std::size_t v = b * kBlock; v != std::min(vertexCount, (b + 1) * kBlock); ++v) {
            const std::size_t count = copiesOf(v);
            for (std::size_t copy = 0; copy < count; ++copy) {
                const std::size_t out = startOf[v] + copy;
                outPositions[out] = positions[v];
                outNormals[out] = copy == 0 ? firstNormal[v] : splits[b].normals[extra++];
                if (!outTexcoords.empty()) outTexcoords[out] = arrays.texcoords[v];
            }
        }
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            triangles[i] = glm::uvec3(startOf[t.x], startOf[t.y], startOf[t.z]);
        }
    });
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {  // each corner is in one block's list: no two write it
        for (const auto& [corner, copy] : splits[b].slots) triangles[corner / 3][int(corner % 3)] += copy;
    });
    result.addedVertices = outCount > vertexCount ? outCount - vertexCount : 0;
    arrays.positions = std::move(outPositions);
    arrays.normals = std::move(outNormals);
    if (!arrays.texcoords.empty()) arrays.texcoords = std::move(outTexcoords);
    return true;
}

}  // namespace celray
