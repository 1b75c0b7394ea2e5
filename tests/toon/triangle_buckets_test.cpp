// The parallel counting sort behind the edge map and the vertex normals (triangle_buckets.hpp),
// and the loads built on it, run in arenas of 1, 2 and 7 workers: the buckets must be those of the
// serial fill (entries in triangle order) and the loaded arrays, normals, counts and warnings byte
// for byte the same whatever the worker count.
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "tests/support/test_support.hpp"
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include "toon/mesh/repair/edge_buckets.hpp"
#include "toon/mesh/repair/mesh_topology.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWorkerCounts[] = {1, 2, 7};

// The serial fill the parallel one must equal: count, prefix sum, then one pass in triangle order.
struct SerialBuckets {
    std::vector<std::uint32_t> start, records;
};

SerialBuckets serialEdgeBuckets(std::size_t vertexCount, const std::vector<glm::uvec3>& triangles) {
    SerialBuckets out;
    out.start.assign(vertexCount + 1, 0);
    for (const glm::uvec3& t : triangles)
        for (int c = 0; c < 3; ++c) ++out.start[glm::min(t[c], t[(c + 1) % 3]) + 1];
    for (std::size_t v = 0; v < vertexCount; ++v) out.start[v + 1] += out.start[v];
    out.records.resize(out.start[vertexCount]);
    std::vector<std::uint32_t> next(out.start.begin(), out.start.end() - 1);
    for (std::size_t i = 0; i < triangles.size(); ++i)
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t a = triangles[i][c], b = triangles[i][(c + 1) % 3];
            out.records[next[glm::min(a, b)]++] = std::uint32_t(3 * i + std::size_t(c));
        }
    return out;
}

// A soup with many more triangles than one chunk, vertices reused at random (long buckets, repeats).
void randomSoup(std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    positions.resize(20000);
    for (glm::vec3& p : positions) p = glm::vec3(unit(rng), unit(rng), unit(rng));
    std::uniform_int_distribution<unsigned> vertex(0, unsigned(positions.size() - 1));
    while (triangles.size() < 300000) {
        const glm::uvec3 t(vertex(rng), vertex(rng), vertex(rng));
        if (t.x != t.y && t.y != t.z && t.x != t.z) triangles.push_back(t);
    }
}

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameLoad(const LoadedMesh& a, const LoadedMesh& b, int workers) {
    EXPECT_TRUE(sameBytes(a.mesh->positions, b.mesh->positions)) << workers;
    EXPECT_TRUE(sameBytes(a.mesh->normals, b.mesh->normals)) << workers;
    EXPECT_TRUE(sameBytes(a.mesh->triangles, b.mesh->triangles)) << workers;
    EXPECT_TRUE(sameBytes(a.mesh->materialSlots, b.mesh->materialSlots)) << workers;
    EXPECT_EQ(a.warnings, b.warnings) << workers;
    EXPECT_EQ(a.mesh->stats.closed, b.mesh->stats.closed) << workers;
    EXPECT_EQ(a.mesh->stats.nonManifoldEdges, b.mesh->stats.nonManifoldEdges) << workers;
    EXPECT_EQ(a.mesh->stats.droppedDegenerate, b.mesh->stats.droppedDegenerate) << workers;
    const double va = a.mesh->stats.signedVolume, vb = b.mesh->stats.signedVolume;
    EXPECT_EQ(std::memcmp(&va, &vb, sizeof va), 0) << workers;
}

}  // namespace

TEST(TriangleBuckets, EdgeBucketsAreTheSerialFillForAnyWorkerCount) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    randomSoup(positions, triangles);
    const SerialBuckets serial = serialEdgeBuckets(positions.size(), triangles);
    for (int workers : kWorkerCounts) {
        tbb::task_arena arena(workers);
        arena.execute([&] {
            // More than one chunk where the arena has more than one worker.
            EXPECT_EQ(triangleBucketChunks(positions.size(), triangles.size()), std::size_t(workers));
            const EdgeBuckets<std::uint32_t, std::uint32_t> buckets = fileEdgesByLowerVertex<std::uint32_t, std::uint32_t>(
                positions.size(), triangles,
                [](std::uint32_t, std::uint32_t, std::size_t i, int corner) { return std::uint32_t(3 * i + std::size_t(corner)); });
            ASSERT_TRUE(sameBytes(buckets.start, serial.start)) << workers;
            EXPECT_EQ(std::memcmp(buckets.records.get(), serial.records.data(), serial.records.size() * sizeof(std::uint32_t)), 0)
                << workers;
        });
    }
}

TEST(TriangleBuckets, NormalsAndTopologyAreTheSameForAnyWorkerCount) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    randomSoup(positions, triangles);
    std::vector<glm::vec3> reference;
    TopologySummary summary;
    for (int workers : kWorkerCounts) {
        tbb::task_arena arena(workers);
        arena.execute([&] {
            const std::vector<glm::vec3> normals = computeVertexNormals(positions, triangles);
            const TopologySummary topology = summarizeTopology(positions, triangles);
            if (workers == 1) {
                reference = normals;
                summary = topology;
                return;
            }
            EXPECT_TRUE(sameBytes(normals, reference)) << workers;
            EXPECT_EQ(topology.boundaryEdges, summary.boundaryEdges) << workers;
            EXPECT_EQ(topology.nonManifoldEdges, summary.nonManifoldEdges) << workers;
            EXPECT_EQ(std::memcmp(&topology.signedVolume, &summary.signedVolume, sizeof(double)), 0) << workers;
        });
    }
}

TEST(TriangleBuckets, BinaryPlyLoadsAreTheSameForAnyWorkerCount) {
    TempDir dir;
    TriangleMesh sphere = makeSphereWithTriangles(200000);
    writePly(dir.file("with_normals.ply"), sphere, true);
    sphere.normals.clear();
    writePly(dir.file("without_normals.ply"), sphere, true);
    for (const char* name : {"with_normals.ply", "without_normals.ply"}) {
        for (bool flip : {false, true}) {
            MeshLoadOptions options;
            options.flipNormals = flip;
            LoadedMesh reference;
            for (int workers : kWorkerCounts) {
                tbb::task_arena arena(workers);
                LoadedMesh loaded;
                arena.execute([&] { loaded = loadMesh(dir.file(name), options); });
                ASSERT_NE(loaded.mesh, nullptr) << name;
                EXPECT_TRUE(loaded.mesh->stats.closed) << name;
                if (workers == 1)
                    reference = loaded;
                else
                    expectSameLoad(reference, loaded, workers);
            }
        }
    }
}
