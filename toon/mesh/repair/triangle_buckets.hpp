#pragma once
// Private to toon/mesh: the three entries of every triangle (one per corner or per edge) filed into
// buckets by a key below keyCount, as a stable counting sort that runs in parallel. The triangles
// are cut into one contiguous chunk per worker; each chunk counts its own keys, one pass over the
// keys turns the counts into every chunk's first slot in every bucket (the chunks in triangle
// order), and each chunk then fills its own slots in triangle order. So every bucket holds its
// entries in triangle order, corner order within a triangle — where the serial fill puts them —
// and the arrays are byte-identical whatever the number of chunks or threads.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include <glm/glm.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "toon/mesh/huge_pages.hpp"

namespace celray {

template <typename Offset, typename Record>
struct TriangleBuckets {
    std::vector<Offset> start;          // bucket of key k: records[start[k], start[k + 1])
    std::unique_ptr<Record[]> records;  // three per triangle

    Record* begin(std::size_t k) const { return records.get() + std::size_t(start[k]); }
    Record* end(std::size_t k) const { return records.get() + std::size_t(start[k + 1]); }
};

// How many chunks the triangles are cut into: one per worker, as long as each chunk has enough
// triangles to pay for its own count array over all keys.
inline std::size_t triangleBucketChunks(std::size_t keyCount, std::size_t triangles) {
    constexpr std::size_t kMinTriangles = std::size_t(1) << 15, kMaxChunks = 16;
    const std::size_t workers = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    std::size_t chunks = std::min({workers, kMaxChunks, std::max<std::size_t>(1, triangles / kMinTriangles)});
    // Every chunk zeroes and scans keyCount counters; keep that below the entries' own work.
    while (chunks > 1 && chunks * keyCount > 6 * triangles) --chunks;
    return chunks;
}

// `keyOf(t, corner)` is the key of triangle t's entry `corner` (0, 1, 2), below keyCount;
// `recordOf(t, i, corner)` what is filed for it (i: the triangle's index). Offset must hold
// 3 * triangles.size().
template <typename Offset, typename Record, typename KeyOf, typename RecordOf>
TriangleBuckets<Offset, Record> fileTriangleEntries(std::size_t keyCount, const std::vector<glm::uvec3>& triangles, KeyOf keyOf,
                                                    RecordOf recordOf) {
    TriangleBuckets<Offset, Record> buckets;
    const std::size_t chunks = triangleBucketChunks(keyCount, triangles.size());
    const std::size_t perChunk = (triangles.size() + chunks - 1) / chunks;
    auto chunkBegin = [&](std::size_t c) { return std::min(triangles.size(), c * perChunk); };

    // counts[c * keyCount + k]: first chunk c's entries under key k, then its next slot there.
    // Each chunk zeroes its own counters, so their pages are first touched in parallel too.
    const std::unique_ptr<Offset[]> counts(new Offset[chunks * keyCount]);
    adviseHugePages(counts.get(), chunks * keyCount * sizeof(Offset));
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        Offset* count = counts.get() + c * keyCount;
        std::fill_n(count, keyCount, Offset(0));
        for (std::size_t i = chunkBegin(c); i != chunkBegin(c + 1); ++i)
            for (int corner = 0; corner < 3; ++corner) ++count[keyOf(triangles[i], corner)];
    });

    // Bucket starts and each chunk's first slots: the keys in fixed blocks, each block's total
    // first, then every block placed from the sum of the blocks before it (integers: exact).
    resizeOnHugePages(buckets.start, keyCount + 1);
    constexpr std::size_t kKeyBlock = std::size_t(1) << 14;
    const std::size_t blocks = (keyCount + kKeyBlock - 1) / kKeyBlock;
    std::vector<Offset> blockStart(blocks + 1, Offset(0));
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        Offset total = 0;
        for (std::size_t k = b * kKeyBlock; k != std::min(keyCount, (b + 1) * kKeyBlock); ++k)
            for (std::size_t c = 0; c < chunks; ++c) total += counts[c * keyCount + k];
        blockStart[b + 1] = total;
    });
    for (std::size_t b = 0; b < blocks; ++b) blockStart[b + 1] += blockStart[b];
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        Offset next = blockStart[b];
        for (std::size_t k = b * kKeyBlock; k != std::min(keyCount, (b + 1) * kKeyBlock); ++k) {
            buckets.start[k] = next;
            for (std::size_t c = 0; c < chunks; ++c) {
                const Offset n = counts[c * keyCount + k];
                counts[c * keyCount + k] = next;
                next += n;
            }
        }
    });
    const std::size_t entries = std::size_t(blockStart[blocks]);
    buckets.start[keyCount] = Offset(entries);

    // Every slot is written below: no zero fill (it would touch every record twice).
    buckets.records.reset(new Record[entries]);
    adviseHugePages(buckets.records.get(), entries * sizeof(Record));
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
        Offset* next = counts.get() + c * keyCount;
        Record* records = buckets.records.get();
        for (std::size_t i = chunkBegin(c); i != chunkBegin(c + 1); ++i) {
            const glm::uvec3& t = triangles[i];
            for (int corner = 0; corner < 3; ++corner) records[std::size_t(next[keyOf(t, corner)]++)] = recordOf(t, i, corner);
        }
    });
    return buckets;
}

}  // namespace celray
