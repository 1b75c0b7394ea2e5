// describeMesh on meshes whose answers are known by hand: a cube (shared and split vertices), a
// regular tetrahedron, a fine sphere, an open grid, a fin of three triangles on one edge; the same
// border and crease counts as OpenMesh's half-edge mesh where OpenMesh accepts the mesh; the same
// result for any thread count.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
// OpenMesh's property arrays append default-constructed (uninitialised) points, which GCC reports
// from inside OpenMesh's headers wherever a vertex is added.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <tbb/global_control.h>

#include <celray/error.hpp>
#include <celray/mesh_info.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>

using namespace celray;

namespace {

constexpr double kPi = 3.14159265358979323846;

// An axis-aligned cube of side `side` centred at the origin, wound outward. Split: each face has
// its own four vertices (a flat-shaded cube as files store it, 24 vertices) with the face normal.
TriangleMesh cube(float side, bool split) {
    const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    auto corner = [&](int i) { return side * (glm::vec3(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)) - 0.5f); };
    MeshArrays arrays;
    if (!split)
        for (int i = 0; i < 8; ++i) arrays.positions.push_back(corner(i));
    for (const auto& face : faces) {
        int cycle[4] = {face[0], face[1], face[2], face[3]};
        const glm::vec3 centre = 0.25f * (corner(cycle[0]) + corner(cycle[1]) + corner(cycle[2]) + corner(cycle[3]));
        glm::vec3 normal = glm::cross(corner(cycle[1]) - corner(cycle[0]), corner(cycle[2]) - corner(cycle[0]));
        if (glm::dot(normal, centre) < 0.0f) {
            std::swap(cycle[1], cycle[3]);
            normal = -normal;
        }
        unsigned index[4];
        for (int k = 0; k < 4; ++k) {
            if (split) {
                index[k] = unsigned(arrays.positions.size());
                arrays.positions.push_back(corner(cycle[k]));
                arrays.normals.push_back(glm::normalize(normal));
            } else {
                index[k] = unsigned(cycle[k]);
            }
        }
        arrays.triangles.emplace_back(index[0], index[1], index[2]);
        arrays.triangles.emplace_back(index[0], index[2], index[3]);
    }
    return *meshFromArrays(arrays, split ? "split cube" : "cube").mesh;
}

// Regular tetrahedron on alternate corners of the cube [-1, 1]^3: edge 2√2, volume 8/3, the angle
// between adjacent face normals 180° − 70.53° = 109.47°.
TriangleMesh tetrahedron(bool inward) {
    MeshArrays arrays;
    arrays.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    arrays.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};  // outward, checked by hand
    if (inward)
        for (glm::uvec3& t : arrays.triangles) std::swap(t.y, t.z);
    return *meshFromArrays(arrays, "tetrahedron").mesh;
}

// One vertex per triangle corner, as some OBJ and PLY writers store a mesh.
TriangleMesh splitCorners(const TriangleMesh& mesh) {
    TriangleMesh split;
    split.source = mesh.source + " (split corners)";
    for (const glm::uvec3& t : mesh.triangles) {
        const unsigned first = unsigned(split.positions.size());
        for (int k = 0; k < 3; ++k) split.positions.push_back(mesh.positions[t[k]]);
        split.triangles.emplace_back(first, first + 1, first + 2);
    }
    return split;
}

std::size_t flaggedTriangleEdges(const MeshInfo& info, std::uint8_t kind) {
    std::size_t count = 0;
    for (const auto& edges : info.triangleEdgeKinds)
        for (std::uint8_t k : edges) count += (k & kind) ? 1 : 0;
    return count;
}

// Borders and creases by OpenMesh's half-edge mesh over the welded vertices.
void openMeshCounts(const MeshInfo& info, const TriangleMesh& mesh, float creaseAngle, std::size_t& edges, std::size_t& border,
                    std::size_t& crease) {
    OpenMesh::TriMesh_ArrayKernelT<> reference;
    std::vector<OpenMesh::VertexHandle> handles;
    for (const glm::vec3& p : info.weldedPositions) handles.push_back(reference.add_vertex({p.x, p.y, p.z}));
    for (const glm::uvec3& t : mesh.triangles) {
        const auto face = reference.add_face(handles[info.weldedIndex[t.x]], handles[info.weldedIndex[t.y]], handles[info.weldedIndex[t.z]]);
        ASSERT_TRUE(face.is_valid()) << "OpenMesh refused a face of " << mesh.source;
    }
    edges = reference.n_edges();
    border = crease = 0;
    for (const auto eh : reference.edges()) {
        if (reference.is_boundary(eh)) ++border;
        else if (std::fabs(reference.calc_dihedral_angle(eh)) > double(creaseAngle) * kPi / 180.0) ++crease;
    }
}

}  // namespace

TEST(MeshInfo, CubeHasTwelveCreasesBelowNinetyDegreesAndNoneAbove) {
    for (bool split : {false, true}) {
        const TriangleMesh mesh = cube(2.0f, split);
        const MeshInfo info = describeMesh(mesh);
        EXPECT_EQ(info.vertices, split ? 24u : 8u);
        EXPECT_EQ(info.weldedVertices, 8u);
        EXPECT_EQ(info.triangles, 12u);
        EXPECT_EQ(info.edges, 18u);  // 12 cube edges and 6 face diagonals
        EXPECT_EQ(info.borderEdges, 0u);
        EXPECT_EQ(info.nonManifoldEdges, 0u);
        EXPECT_EQ(info.windingFlipEdges, 0u);
        EXPECT_EQ(info.creaseEdges, 12u);
        EXPECT_FLOAT_EQ(info.creaseAngleDegrees, 30.0f);
        EXPECT_TRUE(info.closed);
        EXPECT_NEAR(info.signedVolume, 8.0, 1e-12);
        EXPECT_EQ(info.boundsMin, glm::vec3(-1.0f));
        EXPECT_EQ(info.boundsMax, glm::vec3(1.0f));
        // Each triangle has two cube edges and one diagonal.
        for (const auto& edges : info.triangleEdgeKinds)
            EXPECT_EQ(std::count(edges.begin(), edges.end(), std::uint8_t(kCreaseEdge)), 2);
        ASSERT_EQ(info.featureEdges.size(), 12u);
        for (const FeatureEdge& e : info.featureEdges) {
            EXPECT_LT(e.a, e.b);
            EXPECT_EQ(e.kind, kCreaseEdge);
            // A cube edge joins corners that differ in one coordinate, by the side.
            const glm::vec3 d = glm::abs(info.weldedPositions[e.b] - info.weldedPositions[e.a]);
            EXPECT_FLOAT_EQ(d.x + d.y + d.z, 2.0f);
            EXPECT_FLOAT_EQ(std::max({d.x, d.y, d.z}), 2.0f);
        }
        EXPECT_EQ(describeMesh(mesh, 89.0f).creaseEdges, 12u);
        EXPECT_EQ(describeMesh(mesh, 91.0f).creaseEdges, 0u);
        EXPECT_TRUE(describeMesh(mesh, 91.0f).featureEdges.empty());
    }
    EXPECT_NEAR(describeMesh(cube(0.5f, true)).signedVolume, 0.125, 1e-12);
}

TEST(MeshInfo, AWindingFlipIsCountedAndMakesNoCrease) {
    TriangleMesh mesh = cube(2.0f, false);
    std::swap(mesh.triangles[0].y, mesh.triangles[0].z);  // half of one face wound inward
    const MeshInfo info = describeMesh(mesh);
    EXPECT_EQ(info.windingFlipEdges, 3u);  // its diagonal and its two cube edges
    EXPECT_EQ(info.creaseEdges, 12u);
    EXPECT_TRUE(info.closed);
}

TEST(MeshInfo, RegularTetrahedron) {
    const MeshInfo info = describeMesh(tetrahedron(false));
    EXPECT_EQ(info.weldedVertices, 4u);
    EXPECT_EQ(info.edges, 6u);
    EXPECT_EQ(info.creaseEdges, 6u);
    EXPECT_TRUE(info.closed);
    EXPECT_NEAR(info.signedVolume, 8.0 / 3.0, 1e-12);
    const double normalAngle = 180.0 - std::acos(1.0 / 3.0) * 180.0 / kPi;  // 109.47°
    EXPECT_EQ(describeMesh(tetrahedron(false), float(normalAngle) - 0.01f).creaseEdges, 6u);
    EXPECT_EQ(describeMesh(tetrahedron(false), float(normalAngle) + 0.01f).creaseEdges, 0u);
    EXPECT_NEAR(describeMesh(tetrahedron(true)).signedVolume, -8.0 / 3.0, 1e-12);
}

TEST(MeshInfo, FineSphereIsClosedWithoutCreasesAndHoldsItsVolume) {
    const float radius = 1.5f;
    const int segments = 128, rings = 64;
    const TriangleMesh mesh = makeSphere(glm::vec3(0.25f, -1.0f, 2.0f), radius, segments, rings);
    const MeshInfo info = describeMesh(mesh);
    EXPECT_EQ(info.creaseEdges, 0u);
    EXPECT_EQ(info.borderEdges, 0u);
    EXPECT_TRUE(info.closed);
    EXPECT_EQ(info.weldedVertices, info.vertices);
    // Euler's formula for a sphere: V − E + F = 2.
    EXPECT_EQ(std::int64_t(info.weldedVertices) - std::int64_t(info.edges) + std::int64_t(info.triangles), 2);
    // An inscribed polyhedron: a little less than the ball, by well under half a percent here.
    const double ball = 4.0 / 3.0 * kPi * std::pow(double(radius), 3);
    EXPECT_LT(info.signedVolume, ball);
    EXPECT_GT(info.signedVolume, 0.995 * ball);
    const MeshInfo split = describeMesh(splitCorners(mesh));
    EXPECT_EQ(split.vertices, 3 * info.triangles);
    EXPECT_EQ(split.weldedVertices, info.vertices);
    EXPECT_EQ(split.edges, info.edges);
    EXPECT_EQ(split.creaseEdges, 0u);
    EXPECT_TRUE(split.closed);
    EXPECT_EQ(split.signedVolume, info.signedVolume);
    // Adjacent faces of this sphere differ by about 360° / 128 = 2.8°: at 1° its edges crease.
    EXPECT_GT(describeMesh(mesh, 1.0f).creaseEdges, 0u);
}

TEST(MeshInfo, OpenGridBorderIsItsPerimeter) {
    const int cells = 7;
    const MeshInfo info = describeMesh(makeGroundPlane(2.0f, 0.5f, cells));
    EXPECT_EQ(info.borderEdges, std::size_t(4 * cells));
    EXPECT_EQ(info.edges, std::size_t(3 * cells * cells + 2 * cells));  // rows, columns, diagonals
    EXPECT_EQ(info.creaseEdges, 0u);
    EXPECT_EQ(info.nonManifoldEdges, 0u);
    EXPECT_FALSE(info.closed);
    EXPECT_EQ(flaggedTriangleEdges(info, kBorderEdge), std::size_t(4 * cells));
    for (const FeatureEdge& e : info.featureEdges) {
        EXPECT_EQ(e.kind, kBorderEdge);
        const glm::vec3 a = info.weldedPositions[e.a], b = info.weldedPositions[e.b];
        // On the perimeter: both ends on one side of the square.
        const bool onX = (std::fabs(a.x) == 2.0f && a.x == b.x), onZ = (std::fabs(a.z) == 2.0f && a.z == b.z);
        EXPECT_TRUE(onX || onZ) << a.x << "," << a.z << " - " << b.x << "," << b.z;
    }
    EXPECT_EQ(info.boundsMin, glm::vec3(-2.0f, 0.5f, -2.0f));
    EXPECT_EQ(info.boundsMax, glm::vec3(2.0f, 0.5f, 2.0f));
}

TEST(MeshInfo, FinOfThreeTrianglesOnOneEdgeIsNonManifold) {
    MeshArrays arrays;
    arrays.positions = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}};
    arrays.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    const MeshInfo info = describeMesh(*meshFromArrays(arrays, "fin").mesh);
    EXPECT_EQ(info.edges, 7u);
    EXPECT_EQ(info.nonManifoldEdges, 1u);
    EXPECT_EQ(info.borderEdges, 6u);
    EXPECT_EQ(info.creaseEdges, 0u);
    EXPECT_FALSE(info.closed);
    // The shared edge is the first corner pair of every triangle.
    for (const auto& edges : info.triangleEdgeKinds) {
        EXPECT_EQ(edges[0], kNonManifoldEdge);
        EXPECT_EQ(edges[1], kBorderEdge);
        EXPECT_EQ(edges[2], kBorderEdge);
    }
    ASSERT_EQ(info.featureEdges.size(), 7u);
    EXPECT_EQ(info.featureEdges[0].a, 0u);
    EXPECT_EQ(info.featureEdges[0].b, 1u);
    EXPECT_EQ(info.featureEdges[0].kind, kNonManifoldEdge);
}

TEST(MeshInfo, ATriangleWeldingCollapsesIsLeftOutOfTheEdges) {
    // Built directly (the loader would drop it): corners 0 and 3 are one position.
    TriangleMesh mesh;
    mesh.source = "collapsed";
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}};
    mesh.triangles = {{0, 1, 2}, {3, 1, 0}};
    const MeshInfo info = describeMesh(mesh);
    EXPECT_EQ(info.weldedVertices, 3u);
    EXPECT_EQ(info.triangles, 2u);
    EXPECT_EQ(info.edges, 3u);
    EXPECT_EQ(info.borderEdges, 3u);
    EXPECT_EQ(info.triangleEdgeKinds[1], (std::array<std::uint8_t, 3>{0, 0, 0}));
}

TEST(MeshInfo, CountsAgreeWithOpenMeshWhereItAcceptsTheMesh) {
    const std::vector<TriangleMesh> meshes = {cube(1.0f, true), tetrahedron(false), makeGroundPlane(1.0f, 0.0f, 9),
                                              makeTorus(glm::vec3(0.0f), 1.0f, 0.3f, 24, 10), makeSphere(glm::vec3(0.0f), 1.0f, 20, 9)};
    for (const TriangleMesh& mesh : meshes) {
        for (float angle : {5.0f, 30.0f, 60.0f}) {
            const MeshInfo info = describeMesh(mesh, angle);
            std::size_t edges = 0, border = 0, crease = 0;
            openMeshCounts(info, mesh, angle, edges, border, crease);
            EXPECT_EQ(info.edges, edges) << mesh.source << " at " << angle;
            EXPECT_EQ(info.borderEdges, border) << mesh.source << " at " << angle;
            EXPECT_EQ(info.creaseEdges, crease) << mesh.source << " at " << angle;
        }
    }
}

TEST(MeshInfo, SameResultForAnyThreadCount) {
    // Split vertices and several vertex chunks: the weld and the edge list go through the parallel paths.
    const TriangleMesh mesh = splitCorners(makeTorus(glm::vec3(0.1f), 1.0f, 0.4f, 150, 60));
    const MeshInfo reference = [&] {
        tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
        return describeMesh(mesh, 4.0f);
    }();
    ASSERT_GT(reference.creaseEdges, 0u);
    ASSERT_EQ(reference.weldedVertices, 150u * 60u);
    for (std::size_t threads : {2u, 7u}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        const MeshInfo info = describeMesh(mesh, 4.0f);
        EXPECT_EQ(info.creaseEdges, reference.creaseEdges);
        EXPECT_EQ(info.weldedIndex, reference.weldedIndex);
        EXPECT_EQ(info.triangleEdgeKinds, reference.triangleEdgeKinds);
        ASSERT_EQ(info.featureEdges.size(), reference.featureEdges.size());
        for (std::size_t i = 0; i < info.featureEdges.size(); ++i) {
            EXPECT_EQ(info.featureEdges[i].a, reference.featureEdges[i].a);
            EXPECT_EQ(info.featureEdges[i].b, reference.featureEdges[i].b);
            EXPECT_EQ(info.featureEdges[i].kind, reference.featureEdges[i].kind);
        }
        EXPECT_EQ(info.signedVolume, reference.signedVolume);
    }
}

TEST(MeshInfo, ACreaseAngleOutsideZeroTo180IsAnError) {
    const TriangleMesh mesh = cube(1.0f, false);
    for (float angle : {-1.0f, 180.5f, std::nanf("")}) {
        try {
            describeMesh(mesh, angle);
            ADD_FAILURE() << angle;
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()).rfind("cube: crease angle", 0), 0u) << e.what();
        }
    }
    EXPECT_EQ(describeMesh(mesh, 180.0f).creaseEdges, 0u);
}
