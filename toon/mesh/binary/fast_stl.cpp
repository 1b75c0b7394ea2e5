// Binary STL straight into the flat arrays. The 50-byte records are read in parallel; the corners
// are then welded as OpenMesh's STL reader welds them (equal coordinates make one vertex, numbered
// in order of first appearance, a facet whose corners weld together is dropped), by one pass over
// a hash table in corner order instead of the reader's ordered map.
//
// The reader's map compares coordinates with a tolerance of FLT_MIN, which is exact equality for
// every float except the subnormal range (and 0 equals -0); a file with a subnormal or non-finite
// coordinate goes the reader's way, so the welding is always the reader's.
#include "toon/mesh/binary/fast_binary_mesh.hpp"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <strings.h>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "toon/mesh/huge_pages.hpp"

namespace celray {

namespace {

constexpr std::size_t kHeader = 84, kRecord = 50;

// A coordinate's bits with -0 made 0, the only two distinct floats the reader's compare merges
// in the range this path takes.
std::uint32_t keyBits(float f) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    return bits == 0x80000000u ? 0u : bits;
}

bool plainCoordinate(float f) { return f == 0.0f || (std::isfinite(f) && std::fabs(f) >= 2.0f * FLT_MIN); }

// Open addressing, linear probing; a slot holds a vertex number + 1 (0: empty).
class CornerWeld {
public:
    explicit CornerWeld(std::size_t expected) { grow(expected * 2); }

    std::uint32_t vertexOf(const glm::vec3& p, std::vector<glm::vec3>& positions) {
        const std::uint32_t kx = keyBits(p.x), ky = keyBits(p.y), kz = keyBits(p.z);
        for (std::size_t i = hash(kx, ky, kz) & mask_;; i = (i + 1) & mask_) {
            const std::uint32_t slot = slots_[i];
            if (slot == 0) {
                positions.push_back(p);
                slots_[i] = std::uint32_t(positions.size());
                if (positions.size() * 2 > slots_.size()) rehash(positions);
                return std::uint32_t(positions.size() - 1);
            }
            const glm::vec3& q = positions[slot - 1];
            if (keyBits(q.x) == kx && keyBits(q.y) == ky && keyBits(q.z) == kz) return slot - 1;
        }
    }

private:
    static std::size_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
        std::uint64_t h = (std::uint64_t(x) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full) ^
                          (std::uint64_t(z) * 0x165667B19E3779F9ull);
        return std::size_t(h ^ (h >> 29));
    }
    void grow(std::size_t atLeast) {
        std::size_t n = 1024;
        while (n < atLeast) n *= 2;
        slots_.assign(n, 0);
        mask_ = n - 1;
    }
    void rehash(const std::vector<glm::vec3>& positions) {
        grow(slots_.size() * 2);
        for (std::size_t v = 0; v < positions.size(); ++v) {
            const glm::vec3& p = positions[v];
            std::size_t i = hash(keyBits(p.x), keyBits(p.y), keyBits(p.z)) & mask_;
            while (slots_[i] != 0) i = (i + 1) & mask_;
            slots_[i] = std::uint32_t(v + 1);
        }
    }
    std::vector<std::uint32_t> slots_;
    std::size_t mask_ = 0;
};

}  // namespace

std::optional<FastMeshArrays> readBinaryStlFast(const char* data, std::size_t size) {
    if (size < kHeader) return std::nullopt;
    // What the structure check or the reader would take for text (or refuse as UTF-16) goes their way.
    std::size_t i = 0;
    while (i < size && (data[i] == ' ' || (data[i] >= '\t' && data[i] <= '\r'))) ++i;
    if (size - i >= 5 && strncasecmp(data + i, "solid", 5) == 0) return std::nullopt;
    if ((data[0] == '\xff' && data[1] == '\xfe') || (data[0] == '\xfe' && data[1] == '\xff')) return std::nullopt;
    std::uint32_t count = 0;
    std::memcpy(&count, data + 80, 4);
    if (count == 0 || kHeader + kRecord * std::uint64_t(count) != size) return std::nullopt;

    // The corners, in file order; the facet normal and attribute bytes are not used (the reader
    // keeps facet normals only as face normals, which celray does not read).
    std::vector<glm::vec3> corners;
    resizeOnHugePages(corners, 3 * std::size_t(count));
    const bool plain = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, count, 1 << 14), true,
        [&](const tbb::blocked_range<std::size_t>& range, bool ok) {
            for (std::size_t t = range.begin(); t != range.end(); ++t) {
                float values[9];
                std::memcpy(values, data + kHeader + t * kRecord + 12, sizeof values);
                for (int k = 0; k < 9; ++k) ok = ok && plainCoordinate(values[k]);
                for (int k = 0; k < 3; ++k) corners[3 * t + k] = glm::vec3(values[3 * k], values[3 * k + 1], values[3 * k + 2]);
            }
            return ok;
        },
        [](bool a, bool b) { return a && b; });
    if (!plain) return std::nullopt;

    FastMeshArrays out;
    out.arrays.positions.reserve(count / 2 + 3);
    out.arrays.triangles.reserve(count);
    CornerWeld weld(count / 2 + 3);
    for (std::size_t t = 0; t < count; ++t) {
        const std::uint32_t a = weld.vertexOf(corners[3 * t], out.arrays.positions);
        const std::uint32_t b = weld.vertexOf(corners[3 * t + 1], out.arrays.positions);
        const std::uint32_t c = weld.vertexOf(corners[3 * t + 2], out.arrays.positions);
        if (a != b && a != c && b != c) out.arrays.triangles.emplace_back(a, b, c);  // the reader adds no face otherwise
    }
    if (out.arrays.triangles.empty()) return std::nullopt;  // the reader's "no faces" message
    out.faces = out.arrays.triangles.size();
    return out;
}

}  // namespace celray
