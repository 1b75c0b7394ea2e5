#pragma once
// Every edge of a triangle list, filed by its smaller vertex: the edge map both the loader's
// topology summary and the feature-edge analysis read. A counting sort, run in parallel
// (triangle_buckets.hpp), instead of sorting all 3T edge keys; a vertex's bucket is short (its
// valence, about six), so a reader sorts it in place and finds the uses of one edge as a run of
// equal records.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "toon/mesh/repair/triangle_buckets.hpp"

namespace celray {

template <typename Offset, typename Record>
using EdgeBuckets = TriangleBuckets<Offset, Record>;

// `record(low, high, triangle, corner)` makes what is filed for the edge from corner `corner` to
// corner `corner + 1` (mod 3) of `triangle`, whose smaller vertex is `low`. Indices must be below
// vertexCount. Each bucket holds its records in triangle order, for any thread count.
template <typename Offset, typename Record, typename MakeRecord>
EdgeBuckets<Offset, Record> fileEdgesByLowerVertex(std::size_t vertexCount, const std::vector<glm::uvec3>& triangles,
                                                   MakeRecord record) {
    return fileTriangleEntries<Offset, Record>(
        vertexCount, triangles, [](const glm::uvec3& t, int corner) { return std::size_t(glm::min(t[corner], t[(corner + 1) % 3])); },
        [&record](const glm::uvec3& t, std::size_t i, int corner) {
            const std::uint32_t a = t[corner], b = t[(corner + 1) % 3];
            return record(glm::min(a, b), glm::max(a, b), i, corner);
        });
}

}  // namespace celray
