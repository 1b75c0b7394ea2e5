#include "toon/mesh/repair/vertex_weld.hpp"

#include <cstring>
#include <limits>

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
    // One serial pass with an open-addressing table of the first vertex at each position: linear
    // time (a sort of the positions took four times as long on a 1M-triangle sphere), and the
    // order of first appearance comes for free.
    std::size_t capacity = 16;
    while (capacity < 2 * positions.size()) capacity *= 2;
    constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> table(capacity, kEmpty);  // welded index, or empty
    WeldedVertices welded;
    welded.index.resize(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::vec3& p = positions[v];
        std::size_t slot = std::size_t(hashOf(bitsOf(p))) & (capacity - 1);
        while (table[slot] != kEmpty && welded.positions[table[slot]] != p) slot = (slot + 1) & (capacity - 1);
        if (table[slot] == kEmpty) {
            table[slot] = std::uint32_t(welded.positions.size());
            welded.positions.push_back(p);
        }
        welded.index[v] = table[slot];
    }
    return welded;
}

}  // namespace celray
