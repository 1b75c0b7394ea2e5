// Auto smooth's two builders of the smooth fans (toon/mesh/repair/smooth_fans.hpp) give the same bits:
// the parallel one, on every surface it takes, against the OpenMesh half-edge mesh, with the
// triangles in their order and shuffled (which face closes a vertex's ring changes where a
// ring's sum starts), with borders, sharp edges, folded and degenerate faces; the parallel one
// refuses the non-manifold surfaces it cannot build, and the whole auto smooth and both welds give
// the same bits on 1, 2 and 8 threads.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <tuple>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <celray/procedural_meshes.hpp>

#include "toon/mesh/repair/mesh_weld.hpp"
#include "toon/mesh/repair/smooth_fans.hpp"
#include "toon/mesh/repair/smooth_normals.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"
#include "toon/mesh/repair/vertex_weld.hpp"

using namespace celray;

namespace {

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0);
}

// A sphere with bumps (so some edges are sharp at small angles), stored one vertex per corner as
// a file split at every face does, its triangles in the generator's order or shuffled.
MeshArrays bumpySphere(std::size_t triangles, bool shuffled) {
    const TriangleMesh sphere = makeSphereWithTriangles(triangles);
    std::vector<glm::uvec3> order = sphere.triangles;
    if (shuffled) std::shuffle(order.begin(), order.end(), std::mt19937(7));
    MeshArrays out;
    for (const glm::uvec3& t : order) {
        const auto base = std::uint32_t(out.positions.size());
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = t[k];
            out.positions.push_back(sphere.positions[v] * (1.0f + 0.05f * float((v * 2654435761u) % 7) / 7.0f));
        }
        out.triangles.emplace_back(base, base + 1, base + 2);
    }
    return out;
}

struct Fans {
    SmoothFans openMesh, parallel;
    bool parallelTook = false;
};

Fans bothBuilders(const MeshArrays& mesh, double degrees) {
    std::vector<glm::vec3> faceNormals;
    for (const glm::uvec3& t : mesh.triangles)
        faceNormals.push_back(faceNormal(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]));
    const WeldedVertices welded = weldByPosition(mesh.positions);
    const SmoothFanInput input{mesh.positions, mesh.triangles, faceNormals, welded.index, welded.positions.size(),
                               degrees * (3.14159265358979323846 / 180.0)};
    Fans fans;
    fans.openMesh = smoothFansWithOpenMesh(input);
    fans.parallelTook = smoothFansInParallel(input, fans.parallel);
    return fans;
}

void expectSameFans(const MeshArrays& mesh, double degrees, const char* what) {
    const Fans fans = bothBuilders(mesh, degrees);
    ASSERT_TRUE(fans.parallelTook) << what;
    EXPECT_EQ(fans.openMesh.isolatedFaces, 0u) << what;
    EXPECT_EQ(fans.parallel.sharpEdges, fans.openMesh.sharpEdges) << what << " at " << degrees;
    EXPECT_EQ(std::memcmp(fans.parallel.cornerNormals.get(), fans.openMesh.cornerNormals.get(), 3 * mesh.triangles.size() * sizeof(glm::vec3)), 0)
        << what << " at " << degrees;
}

}  // namespace

TEST(SmoothFans, ParallelGivesOpenMeshsBitsOnASphere) {
    for (const bool shuffled : {false, true}) {
        const MeshArrays sphere = bumpySphere(100000, shuffled);
        for (const double degrees : {0.0, 1.0, 10.0, 30.0, 180.0}) expectSameFans(sphere, degrees, shuffled ? "shuffled" : "in order");
        EXPECT_GT(bothBuilders(sphere, 10.0).openMesh.sharpEdges, 1000u);  // the sharp edges were exercised
    }
}

TEST(SmoothFans, ParallelGivesOpenMeshsBitsWithBordersAndFoldedFaces) {
    MeshArrays open = bumpySphere(20000, true);
    // The caps cut off: two borders, along which every vertex's ring is a half disc.
    std::vector<glm::uvec3> kept;
    for (const glm::uvec3& t : open.triangles)
        if (std::abs(open.positions[t.x].z + open.positions[t.y].z + open.positions[t.z].z) < 1.5f) kept.push_back(t);
    ASSERT_LT(kept.size(), open.triangles.size());
    open.triangles = kept;
    for (const double degrees : {0.0, 10.0, 180.0}) expectSameFans(open, degrees, "open");

    // Two triangles on the same three points wound against each other: a closed pillow whose faces
    // cancel at every corner (each corner keeps its face's normal), beside a degenerate sliver.
    MeshArrays pillow;
    pillow.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {7, 0, 0}, {6, 1, 0}};
    pillow.triangles = {{0, 1, 2}, {0, 2, 1}, {3, 4, 6}, {4, 5, 6}, {3, 5, 4}};
    for (const double degrees : {0.0, 90.0, 180.0}) expectSameFans(pillow, degrees, "pillow");
}

TEST(SmoothFans, ParallelRefusesWhatOnlyOpenMeshBuilds) {
    // A fin: three faces on one edge.
    MeshArrays fin;
    fin.positions = {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    fin.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 1, 4}};
    // A face wound against its neighbour, and two cones meeting at their tips.
    MeshArrays flipped = bumpySphere(2000, false);
    std::swap(flipped.triangles[100].y, flipped.triangles[100].z);
    MeshArrays bowtie;
    bowtie.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
    for (const MeshArrays* mesh : {&fin, &flipped, &bowtie}) EXPECT_FALSE(bothBuilders(*mesh, 30.0).parallelTook);
    // A face with two corners at one position (OpenMesh's own assertion stops at it: not built here).
    const std::vector<glm::vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}};
    const std::vector<glm::uvec3> repeated = {{0, 1, 2}};
    const std::vector<glm::vec3> faceNormals(1, glm::vec3(0.0f));
    const std::vector<std::uint32_t> welded = {0, 1, 0};
    SmoothFans unused;
    EXPECT_FALSE(smoothFansInParallel(SmoothFanInput{points, repeated, faceNormals, welded, 2, 0.5}, unused));
    // And the whole auto smooth then gives OpenMesh's result, which is what it gave before.
    for (const MeshArrays* mesh : {&fin, &flipped, &bowtie}) {
        MeshArrays fastest = *mesh, reference = *mesh;
        autoSmoothNormals(fastest, 30.0f, SmoothFanBuilder::Fastest);
        autoSmoothNormals(reference, 30.0f, SmoothFanBuilder::OpenMesh);
        EXPECT_TRUE(sameBits(fastest.normals, reference.normals));
        EXPECT_EQ(fastest.triangles, reference.triangles);
    }
}

TEST(SmoothFans, SameBitsOnOneTwoAndEightThreadsAndAsOpenMesh) {
    MeshArrays input = bumpySphere(200000, true);
    input.texcoords.resize(input.positions.size());
    for (std::size_t v = 0; v < input.positions.size(); ++v)  // a seam: the weld keeps it, the smoothing crosses it
        input.texcoords[v] = glm::vec2(input.positions[v].x > 0.0f ? 1.0f : 0.0f, 0.5f);
    const auto run = [&](int threads, SmoothFanBuilder builder) {
        MeshArrays mesh = input;
        tbb::task_arena arena(threads);
        arena.execute([&] {
            weldMeshVertices(mesh, false);
            autoSmoothNormals(mesh, 10.0f, builder);
        });
        return mesh;
    };
    const MeshArrays reference = run(1, SmoothFanBuilder::OpenMesh);
    EXPECT_LT(reference.positions.size(), input.positions.size() * 2 / 3);  // the weld merged corners, the split kept most
    for (const int threads : {1, 2, 8}) {
        const MeshArrays mesh = run(threads, SmoothFanBuilder::Fastest);
        EXPECT_TRUE(sameBits(mesh.positions, reference.positions)) << threads;
        EXPECT_TRUE(sameBits(mesh.normals, reference.normals)) << threads;
        EXPECT_EQ(mesh.texcoords, reference.texcoords) << threads;
        EXPECT_EQ(mesh.triangles, reference.triangles) << threads;
    }
}

TEST(SmoothFans, DistinctPositionsNeedNoSecondWeld) {
    MeshArrays welded = bumpySphere(20000, true);
    weldMeshVertices(welded, false);
    MeshArrays again = welded, skipped = welded, reference = welded;
    autoSmoothNormals(again, 10.0f);
    autoSmoothNormals(skipped, 10.0f, SmoothFanBuilder::Fastest, true);
    autoSmoothNormals(reference, 10.0f, SmoothFanBuilder::OpenMesh, true);
    EXPECT_TRUE(sameBits(skipped.normals, again.normals));
    EXPECT_EQ(skipped.triangles, again.triangles);
    EXPECT_TRUE(sameBits(reference.normals, again.normals));
}

TEST(SmoothFans, WeldNumbersPositionsInOrderOfFirstAppearanceOnAnyThreadCount) {
    // Positions from a small set, so most repeat; -0 and +0 are one position, NaNs each their own.
    std::vector<glm::vec3> positions;
    std::mt19937 random(3);
    for (int i = 0; i < 300000; ++i) positions.emplace_back(float(random() % 40), float(random() % 40), float(random() % 3) - 1.0f);
    positions[10] = glm::vec3(0.0f, 0.0f, -0.0f);
    positions[11] = glm::vec3(0.0f);
    positions[12] = positions[13] = glm::vec3(std::nanf(""));
    std::map<std::tuple<float, float, float>, std::uint32_t> seen;  // the serial rule, written out
    std::vector<std::uint32_t> expected;
    std::uint32_t groups = 0;
    for (const glm::vec3& p : positions) {
        if (std::isnan(p.x)) {
            expected.push_back(groups++);
            continue;
        }
        const auto [it, added] = seen.emplace(std::make_tuple(p.x + 0.0f, p.y + 0.0f, p.z + 0.0f), groups);
        if (added) ++groups;
        expected.push_back(it->second);
    }
    for (const int threads : {1, 2, 8}) {
        tbb::task_arena arena(threads);
        WeldedVertices welded;
        arena.execute([&] { welded = weldByPosition(positions); });
        EXPECT_EQ(welded.index, expected) << threads;
        ASSERT_EQ(welded.positions.size(), std::size_t(groups)) << threads;
        EXPECT_EQ(welded.index[11], welded.index[10]);
        EXPECT_NE(welded.index[12], welded.index[13]);
    }
}
