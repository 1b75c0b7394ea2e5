#include "toon/mesh/repair/vertex_weld.hpp"

#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/repair/equal_groups.hpp"
#include "toon/mesh/huge_pages.hpp"

namespace celray {

namespace {

// The bits of a position, with -0 made +0 so the two equal coordinates hash alike.
struct PositionBits {
    std::uint32_t x, y, z;
};

PositionBits bitsOf(const glm::vec3& p) {
    const glm::vec3 q = p + glm::vec3(0.0f);  // -0 + 0 is +0
    PositionBits bits;
    std::memcpy(&bits.x, &q.x, 4);
    std::memcpy(&bits.y, &q.y, 4);
    std::memcpy(&bits.z, &q.z, 4);
    return bits;
}

std::uint64_t hashOf(const PositionBits& b) {
    std::uint64_t h = std::uint64_t(b.x) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(b.y) * 0xC2B2AE3D27D4EB4Full;
    h ^= std::uint64_t(b.z) * 0x165667B19E3779F9ull;
    return h ^ (h >> 31);
}

}  // namespace

WeldedVertices weldByPosition(const std::vector<glm::vec3>& positions) {
    // Open addressing, linear in the vertices (a sort of the positions took four times as long on
    // a 1M-triangle sphere), filled in parallel with the order of first appearance kept
    // (equal_groups.hpp).
    EqualGroups groups = groupEqualItems(
        positions.size(), [&](std::size_t v) { return hashOf(bitsOf(positions[v])); },
        [&](std::size_t a, std::size_t b) { return positions[a] == positions[b]; });
    WeldedVertices welded;
    resizeOnHugePages(welded.positions, groups.first.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups.first.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t g = range.begin(); g != range.end(); ++g) welded.positions[g] = positions[groups.first[g]];
    });
    welded.index = std::move(groups.groupOf);
    return welded;
}

}  // namespace celray
