#pragma once
// Private to toon/mesh: items grouped by equality and the groups numbered in order of their first
// item, the rule of both welds (vertex_weld.hpp, mesh_weld.hpp). One open-addressing table shared
// by all threads: each item claims or joins the slot of its group, and a slot keeps the smallest
// item that reached it (an atomic minimum), so every group's first item, and with it the numbering,
// is the one a serial pass in item order gives, for any thread count. The serial pass it replaces
// was a tenth of a second per million vertices on one core while the other waited.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/huge_pages.hpp"

namespace celray {

struct EqualGroups {
    std::vector<std::uint32_t> groupOf;  // per item, its group
    std::vector<std::uint32_t> first;    // per group, its first item (increasing)
};

// `hash(i)` must agree for items `equal(i, j)` calls equal; an item equal to nothing (a NaN) is a
// group of its own. count must be below 2^32 - 1.
template <typename Hash, typename Equal>
EqualGroups groupEqualItems(std::size_t count, Hash hash, Equal equal) {
    constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
    std::size_t capacity = 16;
    while (capacity < 2 * count) capacity *= 2;
    const std::size_t mask = capacity - 1;
    const std::unique_ptr<std::atomic<std::uint32_t>[]> table(new std::atomic<std::uint32_t>[capacity]);
    adviseHugePages(table.get(), capacity * sizeof(std::uint32_t));
    constexpr std::size_t kGrain = std::size_t(1) << 14;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, capacity, kGrain), [&](const auto& range) {
        for (std::size_t s = range.begin(); s != range.end(); ++s) table[s].store(kEmpty, std::memory_order_relaxed);
    });

    EqualGroups groups;
    resizeOnHugePages(groups.groupOf, count);
    std::vector<std::uint32_t>& slotOf = groups.groupOf;  // first the slot of each item's group
    // The compare-exchange waits for its cache line and lets no later load start meanwhile, so
    // each item would wait out one miss into the table in turn (at 5M items, 64 MB: most of the
    // weld). The slots of the items a few places ahead are fetched first, their misses overlapping.
    constexpr std::size_t kAhead = 16;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, kGrain), [&](const auto& range) {
        std::size_t ahead[kAhead];
        for (std::size_t i = range.begin(); i != std::min(range.end(), range.begin() + kAhead); ++i) {
            ahead[i % kAhead] = std::size_t(hash(i)) & mask;
            __builtin_prefetch(&table[ahead[i % kAhead]]);
        }
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const std::uint32_t item = std::uint32_t(i);
            std::size_t slot = ahead[i % kAhead];
            if (i + kAhead < range.end()) {
                ahead[i % kAhead] = std::size_t(hash(i + kAhead)) & mask;
                __builtin_prefetch(&table[ahead[i % kAhead]]);
            }
            for (;;) {
                std::uint32_t held = table[slot].load(std::memory_order_relaxed);
                if (held == kEmpty) {
                    if (table[slot].compare_exchange_strong(held, item, std::memory_order_relaxed)) break;
                    // Another item claimed it first: `held` is that item now; look at it below.
                }
                if (equal(std::size_t(held), i)) {
                    while (item < held && !table[slot].compare_exchange_weak(held, item, std::memory_order_relaxed)) {
                    }
                    break;
                }
                slot = (slot + 1) & mask;  // slots are never emptied, so every item of a group meets the same one
            }
            slotOf[i] = std::uint32_t(slot);
        }
    });

    // Groups numbered by their first items in increasing order: per block a count, the blocks'
    // starts in order (integers), then each block numbers its own.
    constexpr std::size_t kBlock = std::size_t(1) << 16;
    const std::size_t blocks = (count + kBlock - 1) / kBlock;
    std::vector<std::size_t> blockStart(blocks + 1, 0);
    auto isFirst = [&](std::size_t i) { return table[slotOf[i]].load(std::memory_order_relaxed) == std::uint32_t(i); };
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::size_t n = 0;
        for (std::size_t i = b * kBlock; i != std::min(count, (b + 1) * kBlock); ++i) n += isFirst(i);
        blockStart[b + 1] = n;
    });
    for (std::size_t b = 0; b < blocks; ++b) blockStart[b + 1] += blockStart[b];
    resizeOnHugePages(groups.first, blockStart[blocks]);
    // The table's slots take their group's number, then every item reads it from its slot.
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        std::size_t next = blockStart[b];
        for (std::size_t i = b * kBlock; i != std::min(count, (b + 1) * kBlock); ++i)
            if (isFirst(i)) groups.first[next++] = std::uint32_t(i);
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.first.size(), kGrain), [&](const auto& range) {
        for (std::size_t g = range.begin(); g != range.end(); ++g)
            table[slotOf[groups.first[g]]].store(std::uint32_t(g), std::memory_order_relaxed);
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, kGrain), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) slotOf[i] = table[slotOf[i]].load(std::memory_order_relaxed);
    });
    return groups;
}

}  // namespace celray
