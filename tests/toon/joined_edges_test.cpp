// The joined edges and their clusters (toon/mesh/repair/joined_edges.hpp): a cluster ruled out for
// a camera holds no edge that the contour pass's own image test would take, for perspective and
// parallel cameras all round a sphere, a torus and a mesh wound every which way; most of a smooth
// sphere's clusters are ruled out from outside it; the list is the same on 1, 2 and 8 threads.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <tbb/task_arena.h>

#include <celray/procedural_meshes.hpp>

#include "toon/mesh/repair/joined_edges.hpp"

using namespace celray;

namespace {

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

// The camera's centre of projection from its clip transform: the generalised cross product of
// its x, y and w rows (what the contour pass computes), written here by its defining property.
glm::dvec4 centreOf(const glm::dmat4& m) {
    glm::dvec4 rows[3];
    for (int c = 0; c < 4; ++c) rows[0][c] = m[c][0], rows[1][c] = m[c][1], rows[2][c] = m[c][3];
    glm::dvec4 centre;
    for (int i = 0; i < 4; ++i) {
        glm::dmat3 minor;
        for (int r = 0; r < 3; ++r)
            for (int j = 0, col = 0; j < 4; ++j)
                if (j != i) minor[col++][r] = rows[r][j];
        centre[i] = ((i % 2) ? -1.0 : 1.0) * glm::determinant(minor);
    }
    return centre;
}

// The contour pass's per-edge test: both faces on one side of the edge in the image.
bool imageContour(const TriangleMesh& mesh, const JoinedEdge& e, const glm::dmat4& toClip) {
    auto project = [&](std::uint32_t v, glm::dvec2& out) {
        const glm::dvec4 c = toClip * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0);
        if (!(c.w > 0.0)) return false;
        out = glm::dvec2((c.x / c.w + 1.0) * 320.0, (1.0 - c.y / c.w) * 240.0);
        return true;
    };
    glm::dvec2 a, b, o, p;
    if (!project(e.a, a) || !project(e.b, b)) return false;
    if (e.p == kBorderEdge) return true;  // a border is drawn facing or not
    if (!project(e.o, o) || !project(e.p, p)) return false;
    return cross2(b - a, o - a) * cross2(b - a, p - a) > 0.0;
}

struct Counts {
    std::size_t clusters = 0, ruledOut = 0, contours = 0, edges = 0, edgesRuledOut = 0;
};

// For many cameras about the mesh: no contour edge in a ruled-out cluster.
Counts checkCameras(const TriangleMesh& mesh, bool parallel, int cameras) {
    const JoinedEdges joined = joinedEdges(mesh, triangleAdjacency(mesh));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Counts counts;
    for (int k = 0; k < cameras; ++k) {
        glm::dvec3 eye(unit(random), unit(random), unit(random));
        eye = glm::normalize(eye) * (2.2 + 3.0 * std::abs(unit(random)));
        const glm::dvec3 target(0.2 * unit(random), 0.2 * unit(random), 0.0);
        const glm::dmat4 view = glm::lookAt(eye, target, std::abs(eye.y) > 0.9 * glm::length(eye) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
        const glm::dmat4 projection = parallel ? glm::ortho(-2.0, 2.0, -1.5, 1.5, 0.1, 20.0) : glm::perspective(glm::radians(50.0), 4.0 / 3.0, 0.1, 20.0);
        // A model matrix with a shear and a mirror, as a scene object may have.
        glm::dmat4 model(1.0);
        model[1][0] = 0.3, model[2][2] = -1.2;
        const glm::dmat4 toClip = projection * view * model;
        const glm::dvec4 centre = centreOf(toClip);
        for (const JoinedEdgeCluster& cluster : joined.clusters) {
            ++counts.clusters;
            const bool may = clusterMayHoldContour(cluster, centre);
            counts.ruledOut += may ? 0 : 1;
            for (std::uint32_t at = cluster.begin; at != cluster.end; ++at) {
                const std::uint32_t i = joined.order[at];
                const bool edgeMay = edgeMayBeContour(joined, joined.edges[i], mesh.positions[joined.edges[i].a], centre);
                counts.edgesRuledOut += edgeMay ? 0 : 1;
                ++counts.edges;
                if (!imageContour(mesh, joined.edges[i], toClip)) continue;
                ++counts.contours;
                if (!may) ADD_FAILURE() << "camera " << k << ": edge " << i << " is a contour in a ruled-out cluster";
                if (!edgeMay) ADD_FAILURE() << "camera " << k << ": edge " << i << " is a contour but was ruled out by its faces";
            }
        }
    }
    return counts;
}

TEST(JoinedEdges, ARuledOutClusterHoldsNoContourUnderPerspective) {
    const Counts counts = checkCameras(makeSphere(glm::vec3(0.0f), 1.0f, 96, 48), false, 60);
    EXPECT_GT(counts.contours, 1000u);
    // From outside a smooth sphere only the clusters along the silhouette hold contour edges.
    EXPECT_GT(double(counts.ruledOut), 0.6 * double(counts.clusters));
    // Edge by edge, every one that is not a contour but a few at the silhouette.
    EXPECT_GT(double(counts.edgesRuledOut), 0.95 * double(counts.edges));
}

TEST(JoinedEdges, ARuledOutClusterHoldsNoContourUnderAParallelCamera) {
    const Counts counts = checkCameras(makeTorus(glm::vec3(0.0f), 1.0f, 0.4f, 96, 48), true, 60);
    EXPECT_GT(counts.contours, 1000u);
    EXPECT_GT(double(counts.ruledOut), 0.3 * double(counts.clusters));
}

TEST(JoinedEdges, AMeshWoundEveryWhichWayIsStillRightAndNeverRuledOutWrongly) {
    TriangleMesh mesh = makeSphere(glm::vec3(0.0f), 1.0f, 64, 32);
    for (std::size_t t = 0; t < mesh.triangleCount(); t += 3) std::swap(mesh.triangles[t].y, mesh.triangles[t].z);
    checkCameras(mesh, false, 30);
    // Camera inside the sphere: every face turned the same way about it, nothing is a contour.
    const TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 1.0f, 64, 32);
    const JoinedEdges joined = joinedEdges(sphere, triangleAdjacency(sphere));
    std::size_t ruledOut = 0;
    for (const JoinedEdgeCluster& cluster : joined.clusters) ruledOut += clusterMayHoldContour(cluster, glm::dvec4(0.1, 0.0, 0.0, 1.0)) ? 0 : 1;
    EXPECT_GT(ruledOut, joined.clusters.size() / 2);
}

TEST(JoinedEdges, TheSameOnAnyThreadCount) {
    const TriangleMesh mesh = makeSphereWithTriangles(200000);
    const TriangleAdjacency adjacency = triangleAdjacency(mesh);
    auto on = [&](int threads) { return tbb::task_arena(threads).execute([&] { return joinedEdges(mesh, adjacency); }); };
    const JoinedEdges one = on(1), two = on(2), eight = on(8);
    ASSERT_GT(one.edges.size(), 290000u);
    std::vector<std::uint32_t> sorted = one.order;  // every edge in exactly one patch
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i);
    for (const JoinedEdges* other : {&two, &eight}) {
        ASSERT_EQ(other->edges.size(), one.edges.size());
        ASSERT_EQ(other->clusters.size(), one.clusters.size());
        ASSERT_EQ(other->order, one.order);
        for (std::size_t i = 0; i < one.edges.size(); ++i) {
            const JoinedEdge &x = one.edges[i], &y = other->edges[i];
            ASSERT_TRUE(x.a == y.a && x.b == y.b && x.o == y.o && x.p == y.p && x.triangle == y.triangle) << i;
        }
        for (std::size_t k = 0; k < one.clusters.size(); ++k) {
            EXPECT_EQ(other->clusters[k].radius, one.clusters[k].radius);
            EXPECT_EQ(other->clusters[k].cosHalf, one.clusters[k].cosHalf);
        }
    }
}

}  // namespace
