#include "tracer/embree/bvh/world_geometry.hpp"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <unordered_set>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace celray {

float copyWorldVertices(const TriangleMesh& mesh, const glm::mat4& model, glm::vec3* vertices) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.vertexCount(), 1 << 14), 0.0f,
        [&](const tbb::blocked_range<std::size_t>& range, float largest) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                const glm::vec3 p = glm::vec3(model * glm::vec4(mesh.positions[v], 1.0f));
                vertices[v] = p;
                const glm::vec3 a = glm::abs(p);
                largest = std::fmax(largest, std::fmax(a.x, std::fmax(a.y, a.z)));
            }
            return largest;
        },
        [](float a, float b) { return std::fmax(a, b); });
}

float instanceScale(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& model) {
    float scale = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? hi.x : lo.x, (corner & 2) ? hi.y : lo.y, (corner & 4) ? hi.z : lo.z);
        const glm::vec3 a = glm::abs(glm::vec3(model * glm::vec4(p, 1.0f)));
        scale = std::fmax(scale, std::fmax(a.x, std::fmax(a.y, a.z)));
    }
    return scale;
}

glm::mat3 cofactor(const glm::mat3& m) { return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1])); }

namespace {
// A 64-bit multiply-rotate hash of `bytes` bytes, in fixed chunks hashed in parallel and folded in
// chunk order, so the value does not depend on the thread count.
std::uint64_t hashBytes(const void* data, std::size_t bytes) {
    constexpr std::size_t kChunk = std::size_t(1) << 16;
    const auto* base = static_cast<const unsigned char*>(data);
    const std::size_t chunks = (bytes + kChunk - 1) / kChunk;
    std::vector<std::uint64_t> hashes(chunks);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks, 4), [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t c = range.begin(); c != range.end(); ++c) {
            const std::size_t begin = c * kChunk, end = std::min(bytes, begin + kChunk);
            std::uint64_t h = 0x9e3779b97f4a7c15ull ^ c;
            std::size_t i = begin;
            for (; i + 8 <= end; i += 8) {
                std::uint64_t word;
                std::memcpy(&word, base + i, 8);
                h = (h ^ word) * 0xff51afd7ed558ccdull;
                h ^= h >> 32;
            }
            for (; i < end; ++i) h = (h ^ base[i]) * 0x100000001b3ull;
            hashes[c] = h;
        }
    });
    std::uint64_t folded = bytes;
    for (const std::uint64_t h : hashes) folded = (folded ^ h) * 0xc4ceb9fe1a85ec53ull, folded ^= folded >> 29;
    return folded;
}
}  // namespace

MeshFingerprint meshFingerprint(const TriangleMesh& mesh) {
    MeshFingerprint f;
    f.vertices = mesh.vertexCount();
    f.triangles = mesh.triangleCount();
    f.triangleData = mesh.triangles.data();
    f.hash = hashBytes(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3)) * 31u ^
             hashBytes(mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3));
    return f;
}

std::vector<std::pair<const TriangleMesh*, MeshFingerprint>> fingerprintMeshes(const std::vector<const TriangleMesh*>& meshes) {
    std::vector<std::pair<const TriangleMesh*, MeshFingerprint>> out;
    std::unordered_set<const TriangleMesh*> seen;
    for (const TriangleMesh* mesh : meshes)
        if (seen.insert(mesh).second) out.emplace_back(mesh, meshFingerprint(*mesh));
    return out;
}

}  // namespace celray
