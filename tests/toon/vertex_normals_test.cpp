// The faster setup stages give the results of the plain algorithms they replaced, for any thread
// count: vertex normals as the serial scatter over triangles, the topology summary as a sort of
// all edge keys.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "toon/mesh/repair/mesh_topology.hpp"
#include <celray/procedural_meshes.hpp>
#include "toon/mesh/repair/vertex_normals.hpp"

using namespace celray;

namespace {

std::vector<glm::vec3> serialNormals(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles) {
    std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : triangles) {
        const glm::vec3 f = faceNormal(positions[t.x], positions[t.y], positions[t.z]);
        normals[t.x] += f;
        normals[t.y] += f;
        normals[t.z] += f;
    }
    for (glm::vec3& n : normals) {
        const float len = std::sqrt(glm::dot(n, n));
        if (len != 0.0f) n /= len;
    }
    return normals;
}

void sortedEdgeCounts(const std::vector<glm::uvec3>& triangles, std::size_t& boundary, std::size_t& nonManifold) {
    std::vector<std::uint64_t> edges;
    for (const glm::uvec3& t : triangles) {
        const std::uint32_t v[3] = {t.x, t.y, t.z};
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t a = std::min(v[k], v[(k + 1) % 3]), b = std::max(v[k], v[(k + 1) % 3]);
            edges.push_back((a << 32) | b);
        }
    }
    std::sort(edges.begin(), edges.end());
    boundary = nonManifold = 0;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j] == edges[i]) ++j;
        boundary += j - i == 1;
        nonManifold += j - i > 2;
        i = j;
    }
}

// A random soup over few vertices: shared, doubled and fan edges of every multiplicity.
void randomSoup(unsigned seed, std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    positions.resize(300);
    for (glm::vec3& p : positions) p = glm::vec3(unit(rng), unit(rng), unit(rng));
    std::uniform_int_distribution<unsigned> vertex(0, 299);
    triangles.clear();
    for (int i = 0; i < 5000; ++i) {
        const glm::uvec3 t(vertex(rng), vertex(rng), vertex(rng));
        if (t.x != t.y && t.y != t.z && t.x != t.z) triangles.push_back(t);
    }
    for (int i = 0; i < 200; ++i) triangles.push_back(triangles[std::size_t(i)]);  // doubled faces
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace

TEST(MeshNormalsAndTopology, VertexNormalsAreTheSerialScatterForAnyThreadCount) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    randomSoup(3, positions, triangles);
    const TriangleMesh sphere = makeSphereWithTriangles(200000);
    for (int threads : {1, 2, 4}) {
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        EXPECT_TRUE(sameBits(computeVertexNormals(positions, triangles), serialNormals(positions, triangles))) << threads;
        EXPECT_TRUE(sameBits(computeVertexNormals(sphere.positions, sphere.triangles), serialNormals(sphere.positions, sphere.triangles)))
            << threads;
    }
}

TEST(MeshNormalsAndTopology, TopologyCountsAreThoseOfSortingEveryEdge) {
    for (unsigned seed : {1u, 2u, 3u}) {
        std::vector<glm::vec3> positions;
        std::vector<glm::uvec3> triangles;
        randomSoup(seed, positions, triangles);
        std::size_t boundary = 0, nonManifold = 0;
        sortedEdgeCounts(triangles, boundary, nonManifold);
        const TopologySummary summary = summarizeTopology(positions, triangles);
        EXPECT_EQ(summary.boundaryEdges, boundary);
        EXPECT_EQ(summary.nonManifoldEdges, nonManifold);
        EXPECT_GT(nonManifold, 0u);
        EXPECT_FALSE(summary.closed);
    }
    const TriangleMesh torus = makeTorus(glm::vec3(0.0f), 1.0f, 0.3f, 64, 32);
    const TopologySummary closed = summarizeTopology(torus.positions, torus.triangles);
    EXPECT_TRUE(closed.closed);
    EXPECT_EQ(closed.boundaryEdges, 0u);
    TriangleMesh open = torus;
    open.triangles.pop_back();
    const TopologySummary holed = summarizeTopology(open.positions, open.triangles);
    EXPECT_FALSE(holed.closed);
    EXPECT_EQ(holed.boundaryEdges, 3u);
}
