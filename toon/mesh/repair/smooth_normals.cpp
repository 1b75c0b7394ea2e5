#include "toon/mesh/repair/smooth_normals.hpp"

#include <cstdint>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"
#include "toon/mesh/repair/smooth_fans.hpp"
#include "toon/mesh/repair/triangle_buckets.hpp"
#include "toon/mesh/repair/smooth_distinct.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"
#include "toon/mesh/repair/vertex_weld.hpp"

namespace celray {

AutoSmoothResult autoSmoothNormals(MeshArrays& arrays, float angleDegrees, SmoothFanBuilder builder, bool positionsDistinct) {
    AutoSmoothResult result;
    const double limit = double(angleDegrees) * (3.14159265358979323846 / 180.0);
    // Distinct positions (the usual welded mesh) take one pass for fans and split together.
    if (positionsDistinct && builder == SmoothFanBuilder::Fastest && autoSmoothDistinctPositions(arrays, limit, result)) return result;
    const std::vector<glm::vec3>& positions = arrays.positions;
    const std::vector<glm::uvec3>& triangles = arrays.triangles;
    const std::size_t triangleCount = triangles.size();
    std::vector<glm::vec3> faceNormals;
    resizeOnHugePages(faceNormals, triangleCount);  // fresh pages, faulted in by the parallel fill below
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = triangles[i];
            faceNormals[i] = faceNormal(positions[t.x], positions[t.y], positions[t.z]);
        }
    });

    SmoothFans fans;
    {
        WeldedVertices welded;  // distinct positions are their own welded vertices, which the parallel builder does not read
        if (!positionsDistinct) welded = weldByPosition(positions);
        const std::size_t weldedCount = positionsDistinct ? positions.size() : welded.positions.size();
        if (builder == SmoothFanBuilder::OpenMesh || !smoothFansInParallel({positions, triangles, faceNormals, welded.index, weldedCount, limit}, fans)) {
            if (positionsDistinct) {
                welded.index.resize(positions.size());
                for (std::size_t v = 0; v < positions.size(); ++v) welded.index[v] = std::uint32_t(v);
            }
            fans = smoothFansWithOpenMesh({positions, triangles, faceNormals, welded.index, weldedCount, limit});
        }
    }
    result.sharpEdges = fans.sharpEdges;
    result.isolatedFaces = fans.isolatedFaces;
    const glm::vec3* cornerNormals = fans.cornerNormals.get();

    // Split: each input vertex becomes one vertex per distinct normal among its corners, in the
    // order of its first corner with that normal; vertices keep their order.
    const std::size_t vertexCount = positions.size();
    // Corner ids grouped by vertex, increasing (a stable counting sort, in parallel), unless the
    // fans filed them already.
    const TriangleBuckets<std::uint32_t, std::uint32_t> byVertex =
        fans.cornersOfVertex.records ? std::move(fans.cornersOfVertex)
                                     : fileTriangleEntries<std::uint32_t, std::uint32_t>(
                                           vertexCount, triangles, [](const glm::uvec3& t, int corner) { return std::size_t(t[corner]); },
                                           [](const glm::uvec3&, std::size_t i, int corner) { return std::uint32_t(3 * i + std::size_t(corner)); });
    const std::vector<std::uint32_t>& start = byVertex.start;
    const std::uint32_t* cornersOf = byVertex.records.get();
    std::vector<std::uint32_t> splitCount, cornerSlot;
    resizeOnHugePages(splitCount, vertexCount + 1);
    resizeOnHugePages(cornerSlot, 3 * triangleCount);  // which of its vertex's copies a corner uses
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, 1 << 12), [&](const auto& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            std::uint32_t distinct = 0;
            for (std::uint32_t k = start[v]; k != start[v + 1]; ++k) {
                const glm::vec3& n = cornerNormals[cornersOf[k]];
                std::uint32_t slot = 0;
                std::uint32_t seen = start[v];
                for (; slot < distinct; ++slot) {  // the copies so far: their first corners
                    while (cornerSlot[cornersOf[seen]] != slot) ++seen;
                    if (cornerNormals[cornersOf[seen]] == n) break;
                }
                cornerSlot[cornersOf[k]] = slot;
                if (slot == distinct) ++distinct;
            }
            splitCount[v + 1] = distinct;
        }
    });
    for (std::size_t v = 0; v < vertexCount; ++v) splitCount[v + 1] += splitCount[v];
    const std::size_t outCount = splitCount[vertexCount];
    std::vector<glm::vec3> outPositions, outNormals;
    std::vector<glm::vec2> outTexcoords;
    resizeOnHugePages(outPositions, outCount);
    resizeOnHugePages(outNormals, outCount);
    resizeOnHugePages(outTexcoords, arrays.texcoords.empty() ? 0 : outCount);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertexCount, 1 << 12), [&](const auto& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            for (std::uint32_t k = start[v]; k != start[v + 1]; ++k) {
                const std::uint32_t c = cornersOf[k];
                const std::size_t out = splitCount[v] + cornerSlot[c];
                outPositions[out] = positions[v];
                outNormals[out] = cornerNormals[c];
                if (!outTexcoords.empty()) outTexcoords[out] = arrays.texcoords[v];
            }
        }
    });
    // A vertex no triangle uses has no corner; it is dropped with the split (outCount counts corners' copies).
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, triangleCount, 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
            for (int k = 0; k < 3; ++k) arrays.triangles[i][k] = splitCount[triangles[i][k]] + cornerSlot[3 * i + std::size_t(k)];
    });
    result.addedVertices = outCount > vertexCount ? outCount - vertexCount : 0;
    arrays.positions = std::move(outPositions);
    arrays.normals = std::move(outNormals);
    if (!arrays.texcoords.empty()) arrays.texcoords = std::move(outTexcoords);
    return result;
}

}  // namespace celray
