// The welded triangle adjacency (toon/mesh/repair/triangle_adjacency.hpp): a cube stored with split
// normals is one closed surface with every edge hard; a UV sphere with shared normals is closed and
// smooth; a border and a non-manifold edge join nothing; the result is the same on 1, 2 and 8
// threads, and the triangles on either side of a joined edge name each other.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <celray/procedural_meshes.hpp>

#include "toon/mesh/repair/triangle_adjacency.hpp"

using namespace celray;

namespace {

// A unit cube stored as a flat-shaded file stores it: four vertices per face, each with its face's
// normal, so no two faces share a vertex (triangles 2f and 2f + 1 are face f).
TriangleMesh splitCube() {
    TriangleMesh mesh;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            glm::vec3 n(0.0f);
            n[axis] = side ? 1.0f : -1.0f;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            const auto base = std::uint32_t(mesh.positions.size());
            for (int k = 0; k < 4; ++k) {
                glm::vec3 p(0.0f);
                p[axis] = side ? 1.0f : 0.0f;
                p[u] = (k == 1 || k == 2) ? 1.0f : 0.0f;
                p[v] = (k >= 2) ? 1.0f : 0.0f;
                mesh.positions.push_back(p);
                mesh.normals.push_back(n);
            }
            // Wound outward: (u, v, axis) is right-handed.
            if (side) {
                mesh.triangles.emplace_back(base, base + 1, base + 2);
                mesh.triangles.emplace_back(base, base + 2, base + 3);
            } else {
                mesh.triangles.emplace_back(base, base + 2, base + 1);
                mesh.triangles.emplace_back(base, base + 3, base + 2);
            }
        }
    return mesh;
}

bool degenerate(const TriangleMesh& mesh, std::size_t t) {
    const glm::uvec3 v = mesh.triangles[t];
    const glm::vec3 a = mesh.positions[v.x], b = mesh.positions[v.y], c = mesh.positions[v.z];
    return a == b || b == c || c == a;
}

// Every joined edge is joined both ways: the neighbour has t across one of its edges, at the same
// two positions, with the same smooth bit.
void expectSymmetric(const TriangleMesh& mesh, const TriangleAdjacency& adjacency) {
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = adjacency.across[t][std::size_t(k)];
            if (u == kNoTriangle) continue;
            int back = -1;
            for (int j = 0; j < 3; ++j)
                if (adjacency.across[u][std::size_t(j)] == t) back = j;
            ASSERT_GE(back, 0) << "triangle " << t << " edge " << k;
            const glm::vec3 a = mesh.positions[mesh.triangles[t][k]], b = mesh.positions[mesh.triangles[t][(k + 1) % 3]];
            const glm::vec3 c = mesh.positions[mesh.triangles[u][back]], d = mesh.positions[mesh.triangles[u][(back + 1) % 3]];
            EXPECT_TRUE((a == c && b == d) || (a == d && b == c));
            EXPECT_EQ((adjacency.smoothAcross[t] >> k) & 1, (adjacency.smoothAcross[u] >> back) & 1);
        }
}

TEST(TriangleAdjacency, SplitCubeIsWeldedAndEveryEdgeHard) {
    const TriangleMesh cube = splitCube();
    const TriangleAdjacency adjacency = triangleAdjacency(cube);
    ASSERT_EQ(adjacency.across.size(), 12u);
    std::size_t hard = 0;
    for (std::size_t t = 0; t < 12; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = adjacency.across[t][std::size_t(k)];
            ASSERT_NE(u, kNoTriangle) << t << " " << k;
            // Smooth only across a face's own diagonal (its two triangles share those vertices).
            const bool sameFace = u / 2 == t / 2;
            EXPECT_EQ(bool((adjacency.smoothAcross[t] >> k) & 1), sameFace) << t << " " << k;
            hard += !sameFace;
        }
    EXPECT_EQ(hard, 24u);  // the cube's 12 edges, seen from both sides
    expectSymmetric(cube, adjacency);
}

TEST(TriangleAdjacency, SmoothSphereIsClosedAndSmooth) {
    const TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 1.0f, 16, 12);
    const TriangleAdjacency adjacency = triangleAdjacency(sphere);
    std::size_t joined = 0;
    for (std::size_t t = 0; t < sphere.triangleCount(); ++t) {
        if (degenerate(sphere, t)) continue;
        for (int k = 0; k < 3; ++k) {
            EXPECT_NE(adjacency.across[t][std::size_t(k)], kNoTriangle) << t << " " << k;
            EXPECT_TRUE((adjacency.smoothAcross[t] >> k) & 1) << t << " " << k;
            ++joined;
        }
    }
    EXPECT_GT(joined, 16u * 10u * 3u);
    expectSymmetric(sphere, adjacency);
}

TEST(TriangleAdjacency, SplitNormalOnOneEndMakesTheEdgeHard) {
    // Two triangles over one quad, sharing the diagonal's positions; one end's normal differs.
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {1, 1, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {4, 5, 3}};
    TriangleAdjacency adjacency = triangleAdjacency(mesh);
    EXPECT_EQ(adjacency.across[0][2], 1u);
    EXPECT_EQ(adjacency.across[1][0], 0u);
    EXPECT_EQ(adjacency.smoothAcross[0], 0);
    mesh.normals[5] = {0, 0, 1};  // equal values at distinct vertices are smooth
    adjacency = triangleAdjacency(mesh);
    EXPECT_EQ(adjacency.smoothAcross[0], 4);
    EXPECT_EQ(adjacency.smoothAcross[1], 1);
    // The other edges are the quad's border.
    EXPECT_EQ(adjacency.across[0][0], kNoTriangle);
    EXPECT_EQ(adjacency.across[0][1], kNoTriangle);
    EXPECT_EQ(adjacency.across[1][1], kNoTriangle);
    EXPECT_EQ(adjacency.across[1][2], kNoTriangle);
}

TEST(TriangleAdjacency, NonManifoldEdgeJoinsNothing) {
    // Three fins on the edge (0,0,0)-(1,0,0); a fourth triangle hangs off one fin's other edge.
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {1, 1, 1}};
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
    mesh.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 5, 2}};
    const TriangleAdjacency adjacency = triangleAdjacency(mesh);
    for (int t = 0; t < 3; ++t) EXPECT_EQ(adjacency.across[std::size_t(t)][0], kNoTriangle) << t;
    EXPECT_EQ(adjacency.across[0][1], 3u);
    EXPECT_EQ(adjacency.across[3][2], 0u);
    EXPECT_EQ(adjacency.smoothAcross[0], 2);
    expectSymmetric(mesh, adjacency);
}

TEST(TriangleAdjacency, DegenerateTriangleJoinsNothingThroughItsCollapsedEdge) {
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}};
    mesh.normals.assign(4, glm::vec3(0, 0, 1));
    mesh.triangles = {{0, 1, 2}, {0, 1, 3}};
    const TriangleAdjacency adjacency = triangleAdjacency(mesh);
    // Triangle 0 uses the edge (0,0,0)-(1,0,0) twice (corners 0 and 2 weld): three uses, no neighbour.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(adjacency.across[0][std::size_t(k)], kNoTriangle);
    EXPECT_EQ(adjacency.across[1][0], kNoTriangle);
}

TEST(TriangleAdjacency, SameForAnyThreadCount) {
    const TriangleMesh sphere = makeSphereWithTriangles(300000);
    TriangleAdjacency reference;
    tbb::task_arena(1).execute([&] { reference = triangleAdjacency(sphere); });
    for (int threads : {2, 8}) {
        TriangleAdjacency other;
        tbb::task_arena(threads).execute([&] { other = triangleAdjacency(sphere); });
        EXPECT_EQ(other.across, reference.across) << threads;
        EXPECT_EQ(other.smoothAcross, reference.smoothAcross) << threads;
    }
    std::size_t borders = 0;
    for (const auto& a : reference.across)
        for (std::uint32_t u : a) borders += u == kNoTriangle;
    EXPECT_EQ(borders, 0u);  // a closed sphere
}

}  // namespace
