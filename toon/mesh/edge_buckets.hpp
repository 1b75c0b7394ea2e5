#pragma once
// Every edge of a triangle list, filed by its smaller vertex: the edge map both the loader's
// topology summary and the feature-edge analysis read. A counting sort in two linear passes
// instead of sorting all 3T edge keys; a vertex's bucket is short (its valence, about six), so a
// reader sorts it in place and finds the uses of one edge as a run of equal records.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "toon/mesh/huge_pages.hpp"

namespace celray {

template <typename Offset, typename Record>
struct EdgeBuckets {
    std::vector<Offset> start;          // bucket of vertex v: records[start[v], start[v + 1])
    std::unique_ptr<Record[]> records;  // one per triangle edge

    Record* begin(std::size_t v) const { return records.get() + std::size_t(start[v]); }
    Record* end(std::size_t v) const { return records.get() + std::size_t(start[v + 1]); }
};

// `record(low, high, triangle, corner)` makes what is filed for the edge from corner `corner` to
// corner `corner + 1` (mod 3) of `triangle`, whose smaller vertex is `low`. Indices must be below
// vertexCount.
template <typename Offset, typename Record, typename MakeRecord>
EdgeBuckets<Offset, Record> fileEdgesByLowerVertex(std::size_t vertexCount, const std::vector<glm::uvec3>& triangles,
                                                   MakeRecord record) {
    EdgeBuckets<Offset, Record> buckets;
    resizeOnHugePages(buckets.start, vertexCount + 1);  // zeroed
    for (const glm::uvec3& t : triangles) {
        ++buckets.start[std::size_t(glm::min(t.x, t.y)) + 1];
        ++buckets.start[std::size_t(glm::min(t.y, t.z)) + 1];
        ++buckets.start[std::size_t(glm::min(t.z, t.x)) + 1];
    }
    for (std::size_t v = 0; v < vertexCount; ++v) buckets.start[v + 1] += buckets.start[v];
    // Every slot is written below: no zero fill (it would touch every record twice).
    buckets.records.reset(new Record[std::size_t(buckets.start[vertexCount])]);
    adviseHugePages(buckets.records.get(), std::size_t(buckets.start[vertexCount]) * sizeof(Record));
    std::vector<Offset> next(buckets.start.begin(), buckets.start.end() - 1);
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const glm::uvec3& t = triangles[i];
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t a = t[corner], b = t[(corner + 1) % 3];
            const std::uint32_t low = glm::min(a, b), high = glm::max(a, b);
            buckets.records[std::size_t(next[low]++)] = record(low, high, i, corner);
        }
    }
    return buckets;
}

}  // namespace celray
