#include "toon/mesh/repair/mesh_weld.hpp"

#include <cstdint>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "toon/mesh/repair/equal_groups.hpp"

#include "toon/mesh/repair/vertex_normals.hpp"
#include "toon/mesh/repair/vertex_weld.hpp"

namespace celray {

namespace {

// Bits of a float with -0 made +0, so values that compare equal hash alike.
std::uint32_t bitsOf(float f) {
    const float g = f + 0.0f;  // -0 + 0 is +0
    std::uint32_t bits;
    std::memcpy(&bits, &g, 4);
    return bits;
}

std::uint64_t mix(std::uint64_t h, float f) {
    h ^= std::uint64_t(bitsOf(f)) * 0x9E3779B97F4A7C15ull;
    return (h << 27 | h >> 37) * 0xC2B2AE3D27D4EB4Full;
}

struct VertexKey {
    const MeshArrays& arrays;
    bool texcoords, normals;

    std::uint64_t hash(std::size_t v) const {
        const glm::vec3& p = arrays.positions[v];
        std::uint64_t h = mix(mix(mix(0x165667B19E3779F9ull, p.x), p.y), p.z);
        if (texcoords) h = mix(mix(h, arrays.texcoords[v].x), arrays.texcoords[v].y);
        if (normals) h = mix(mix(mix(h, arrays.normals[v].x), arrays.normals[v].y), arrays.normals[v].z);
        return h ^ (h >> 29);
    }
    bool equal(std::size_t a, std::size_t b) const {
        return arrays.positions[a] == arrays.positions[b] && (!texcoords || arrays.texcoords[a] == arrays.texcoords[b]) &&
               (!normals || arrays.normals[a] == arrays.normals[b]);
    }
};

}  // namespace

std::size_t weldMeshVertices(MeshArrays& arrays, bool matchNormals) {
    const std::size_t count = arrays.positions.size();
    const VertexKey key{arrays, !arrays.texcoords.empty(), matchNormals && !arrays.normals.empty()};
    // Open addressing, linear, filled in parallel with the order of first appearance kept
    // (equal_groups.hpp), as weldByPosition does.
    const EqualGroups groups =
        groupEqualItems(count, [&](std::size_t v) { return key.hash(v); }, [&](std::size_t a, std::size_t b) { return key.equal(a, b); });
    const std::vector<std::uint32_t>& newIndex = groups.groupOf;
    const std::vector<std::uint32_t>& kept = groups.first;  // input vertex of each output vertex
    const std::size_t merged = count - kept.size();
    if (merged == 0) return 0;
    // Compacting in place is safe: kept[i] >= i, so no entry is overwritten before it is read.
    for (std::size_t i = 0; i < kept.size(); ++i) {
        arrays.positions[i] = arrays.positions[kept[i]];
        if (!arrays.texcoords.empty()) arrays.texcoords[i] = arrays.texcoords[kept[i]];
        if (!arrays.normals.empty()) arrays.normals[i] = arrays.normals[kept[i]];
    }
    arrays.positions.resize(kept.size());
    if (!arrays.texcoords.empty()) arrays.texcoords.resize(kept.size());
    if (!arrays.normals.empty()) arrays.normals.resize(kept.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, arrays.triangles.size(), 1 << 14), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
            const glm::uvec3 t = arrays.triangles[i];
            arrays.triangles[i] = glm::uvec3(newIndex[t.x], newIndex[t.y], newIndex[t.z]);
        }
    });
    return merged;
}

std::vector<glm::vec3> normalsAcrossSeams(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
    const WeldedVertices welded = weldByPosition(positions);
    if (welded.positions.size() == positions.size()) return computeVertexNormals(positions, triangles);
    std::vector<glm::uvec3> byPosition(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const glm::uvec3 t = triangles[i];
        byPosition[i] = glm::uvec3(welded.index[t.x], welded.index[t.y], welded.index[t.z]);
    }
    const std::vector<glm::vec3> atPositions = computeVertexNormals(welded.positions, byPosition);
    std::vector<glm::vec3> normals(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) normals[v] = atPositions[welded.index[v]];
    return normals;
}

}  // namespace celray
