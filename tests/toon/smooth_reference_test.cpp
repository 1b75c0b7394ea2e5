// Auto smooth (toon/mesh/repair/smooth_normals.hpp) against a brute-force reference written from
// its definition alone: a corner's fan is every face at its position reached across edges that two
// faces share, wound against each other, at no more than the angle; its normal the angle-weighted
// sum of those faces' unit normals. Small meshes made here: a cube stored split per face and one
// stored welded, a cylinder with hard rims and a smooth side, a fin (three faces on one edge), two
// cones touching at their tips and a face wound against its neighbours. Every path (the weld and
// split in one pass, the parallel fans, OpenMesh's half-edge mesh) agrees with the reference to
// float rounding and with each other to the bit, on 1, 2 and 7 threads.
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "toon/mesh/repair/mesh_weld.hpp"
#include "toon/mesh/repair/smooth_fans.hpp"
#include "toon/mesh/repair/smooth_normals.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"

using namespace celray;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Per corner (3 * triangle + corner) its normal by the definition, in double.
std::vector<glm::dvec3> referenceCornerNormals(const MeshArrays& mesh, double degrees) {
    const double limit = degrees * kPi / 180.0;
    std::map<std::tuple<float, float, float>, int> ids;  // positions welded exactly
    auto idOf = [&](std::uint32_t v) {
        const glm::vec3 p = mesh.positions[v] + glm::vec3(0.0f);
        return ids.emplace(std::make_tuple(p.x, p.y, p.z), int(ids.size())).first->second;
    };
    const std::size_t faces = mesh.triangles.size();
    std::vector<std::array<int, 3>> at(faces);
    std::vector<glm::vec3> normal(faces);
    std::map<std::pair<int, int>, std::vector<std::size_t>> directed;  // (from, to) -> faces
    for (std::size_t f = 0; f < faces; ++f) {
        const glm::uvec3 t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k) at[f][std::size_t(k)] = idOf(t[k]);
        normal[f] = faceNormal(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
        for (int k = 0; k < 3; ++k) directed[{at[f][std::size_t(k)], at[f][std::size_t((k + 1) % 3)]}].push_back(f);
    }
    auto uses = [&](int a, int b) {
        const auto it = directed.find({a, b});
        return it == directed.end() ? std::size_t(0) : it->second.size();
    };
    // f and g are smooth neighbours across {p, q}: the edge has exactly these two faces, one each way.
    auto smoothAcross = [&](std::size_t f, int p, int q) -> long {
        if (uses(p, q) + uses(q, p) != 2) return -1;
        const bool forward = uses(p, q) == 1 && directed[{p, q}][0] == f;
        const bool backward = uses(q, p) == 1 && directed[{q, p}][0] == f;
        if (!forward && !backward) return -1;
        const auto other = forward ? directed.find({q, p}) : directed.find({p, q});
        if (other == directed.end()) return -1;  // a border, or both faces one way
        const std::size_t g = other->second[0];
        return normalAngle(normal[f], normal[g]) > limit ? -1 : long(g);
    };
    std::vector<glm::dvec3> out(3 * faces);
    for (std::size_t f = 0; f < faces; ++f) {
        for (int k = 0; k < 3; ++k) {
            const int p = at[f][std::size_t(k)];
            std::set<std::size_t> fan = {f};
            std::vector<std::size_t> open = {f};
            while (!open.empty()) {
                const std::size_t g = open.back();
                open.pop_back();
                int corner = 0;
                while (at[g][std::size_t(corner)] != p) ++corner;
                for (const int q : {at[g][std::size_t((corner + 1) % 3)], at[g][std::size_t((corner + 2) % 3)]}) {
                    const long h = smoothAcross(g, p, q);
                    if (h >= 0 && fan.insert(std::size_t(h)).second) open.push_back(std::size_t(h));
                }
            }
            glm::dvec3 sum(0.0);
            for (const std::size_t g : fan) {
                int corner = 0;
                while (at[g][std::size_t(corner)] != p) ++corner;
                sum += glm::dvec3(normal[g]) * cornerAngle(mesh.positions, mesh.triangles[g], corner);
            }
            const double length = glm::length(sum);
            out[3 * f + std::size_t(k)] = length > 0.0 ? sum / length : glm::dvec3(normal[f]);
        }
    }
    return out;
}

MeshArrays cube(bool splitPerFace) {
    MeshArrays mesh;
    const glm::vec3 corner[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    if (!splitPerFace) mesh.positions.assign(corner, corner + 8);
    for (const auto& q : quads) {
        std::uint32_t id[4];
        for (int k = 0; k < 4; ++k) {
            if (splitPerFace) {
                id[k] = std::uint32_t(mesh.positions.size());
                mesh.positions.push_back(corner[q[k]]);
            } else {
                id[k] = std::uint32_t(q[k]);
            }
        }
        mesh.triangles.emplace_back(id[0], id[1], id[2]);
        mesh.triangles.emplace_back(id[0], id[2], id[3]);
    }
    return mesh;
}

// A closed cylinder of `sides` faces around: side and caps split apart in the file, as exporters write it.
MeshArrays cylinder(int sides) {
    MeshArrays mesh;
    auto ring = [&](float z) {
        const std::uint32_t base = std::uint32_t(mesh.positions.size());
        for (int s = 0; s < sides; ++s) {
            const double a = 2.0 * kPi * s / sides;
            mesh.positions.emplace_back(float(std::cos(a)), float(std::sin(a)), z);
        }
        return base;
    };
    const std::uint32_t low = ring(0.0f), high = ring(2.0f);
    const std::uint32_t capLow = ring(0.0f), capHigh = ring(2.0f);
    const std::uint32_t centreLow = std::uint32_t(mesh.positions.size());
    mesh.positions.emplace_back(0.0f, 0.0f, 0.0f);
    mesh.positions.emplace_back(0.0f, 0.0f, 2.0f);
    for (std::uint32_t s = 0; s < std::uint32_t(sides); ++s) {
        const std::uint32_t n = (s + 1) % std::uint32_t(sides);
        mesh.triangles.emplace_back(low + s, low + n, high + n);
        mesh.triangles.emplace_back(low + s, high + n, high + s);
        mesh.triangles.emplace_back(centreLow, capLow + n, capLow + s);
        mesh.triangles.emplace_back(centreLow + 1, capHigh + s, capHigh + n);
    }
    return mesh;
}

MeshArrays nonManifoldPieces() {
    MeshArrays mesh;
    // A fin: three faces on the edge (0, 1).
    mesh.positions = {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 1, 4}};
    // Two open cones meeting at their tips (5), three faces each (each a half disc at the tip: a
    // closed ring would make OpenMesh shade the later cone's faces flat, each on its own).
    const std::uint32_t tip = 5;
    mesh.positions.emplace_back(5.0f, 0.0f, 0.0f);
    for (const float side : {1.0f, -1.0f}) {
        const std::uint32_t base = std::uint32_t(mesh.positions.size());
        for (int k = 0; k < 4; ++k) {
            const double a = kPi / 2 * k;
            mesh.positions.emplace_back(5.0f + side, float(std::cos(a)), float(std::sin(a)));
        }
        for (std::uint32_t k = 0; k < 3; ++k)
            side > 0 ? mesh.triangles.emplace_back(tip, base + k, base + (k + 1) % 4) : mesh.triangles.emplace_back(tip, base + (k + 1) % 4, base + k);
    }
    // A strip of four faces, the third wound against its neighbours.
    const std::uint32_t s = std::uint32_t(mesh.positions.size());
    for (int k = 0; k < 6; ++k) mesh.positions.emplace_back(10.0f + float(k / 2), float(k % 2), 0.1f * float(k * k % 3));
    mesh.triangles.emplace_back(s, s + 1, s + 2);
    mesh.triangles.emplace_back(s + 1, s + 3, s + 2);
    mesh.triangles.emplace_back(s + 2, s + 4, s + 3);  // flipped
    mesh.triangles.emplace_back(s + 3, s + 5, s + 4);
    return mesh;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0);
}

struct Smoothed {
    MeshArrays mesh;
    AutoSmoothResult result;
};

Smoothed smoothed(const MeshArrays& input, float degrees, bool weldFirst, SmoothFanBuilder builder, int threads) {
    Smoothed out{input, {}};
    tbb::task_arena arena(threads);
    arena.execute([&] {
        if (weldFirst) weldMeshVertices(out.mesh, false);
        out.result = autoSmoothNormals(out.mesh, degrees, builder, weldFirst);
    });
    return out;
}

// Every corner keeps its position and takes the reference normal (to float rounding), and there are
// as many vertices as the reference's distinct normals at each input vertex (at each position where
// the mesh was welded first).
void expectReference(const MeshArrays& input, const Smoothed& got, float degrees, bool welded, const std::string& what) {
    const std::vector<glm::dvec3> reference = referenceCornerNormals(input, degrees);
    ASSERT_EQ(got.mesh.triangles.size(), input.triangles.size()) << what;
    ASSERT_EQ(got.mesh.normals.size(), got.mesh.positions.size()) << what;
    std::set<std::pair<std::tuple<float, float, float>, std::tuple<long, long, long>>> distinct;
    for (std::size_t c = 0; c < 3 * input.triangles.size(); ++c) {
        const std::uint32_t in = input.triangles[c / 3][int(c % 3)], out = got.mesh.triangles[c / 3][int(c % 3)];
        ASSERT_LT(out, got.mesh.positions.size()) << what;
        EXPECT_EQ(got.mesh.positions[out], input.positions[in]) << what << " corner " << c;
        const glm::dvec3 n(got.mesh.normals[out]);
        EXPECT_LT(glm::length(n - reference[c]), 1e-6) << what << " corner " << c << " at " << degrees;
        const glm::vec3 p = welded ? input.positions[in] + glm::vec3(0.0f) : glm::vec3(float(in), 0.0f, 0.0f);
        const glm::dvec3 r = glm::round(reference[c] * 1e4);
        distinct.insert({{p.x, p.y, p.z}, {long(r.x), long(r.y), long(r.z)}});
    }
    EXPECT_EQ(got.mesh.positions.size(), distinct.size()) << what << " at " << degrees;
}

void expectAllPathsAgree(const MeshArrays& input, const std::string& what) {
    for (const float degrees : {0.0f, 30.0f, 60.0f, 100.0f, 180.0f}) {
        const Smoothed reference = smoothed(input, degrees, false, SmoothFanBuilder::OpenMesh, 1);
        expectReference(input, reference, degrees, false, what + ", OpenMesh");
        const Smoothed weldedReference = smoothed(input, degrees, true, SmoothFanBuilder::OpenMesh, 1);
        for (const int threads : {1, 2, 7}) {
            const Smoothed fastest = smoothed(input, degrees, false, SmoothFanBuilder::Fastest, threads);
            EXPECT_TRUE(sameBits(fastest.mesh.normals, reference.mesh.normals)) << what << " " << threads << " threads at " << degrees;
            EXPECT_EQ(fastest.mesh.triangles, reference.mesh.triangles) << what << " " << threads;
            EXPECT_EQ(fastest.result.sharpEdges, reference.result.sharpEdges) << what << " " << threads;
            const Smoothed welded = smoothed(input, degrees, true, SmoothFanBuilder::Fastest, threads);
            expectReference(input, welded, degrees, true, what + ", welded");
            EXPECT_TRUE(sameBits(welded.mesh.normals, weldedReference.mesh.normals)) << what << " welded, " << threads << " threads";
            EXPECT_TRUE(sameBits(welded.mesh.positions, weldedReference.mesh.positions)) << what << " welded, " << threads;
            EXPECT_EQ(welded.mesh.triangles, weldedReference.mesh.triangles) << what << " welded, " << threads;
            EXPECT_EQ(welded.result.sharpEdges, weldedReference.result.sharpEdges) << what << " welded, " << threads;
        }
    }
}

}  // namespace

TEST(SmoothReference, CubeSplitPerFaceAndWelded) {
    expectAllPathsAgree(cube(true), "split cube");
    expectAllPathsAgree(cube(false), "welded cube");
    // At 30 degrees each of the 8 corners is 3 vertices (one per side), the 12 edges sharp, the diagonals not.
    const Smoothed hard = smoothed(cube(true), 30.0f, true, SmoothFanBuilder::Fastest, 2);
    EXPECT_EQ(hard.mesh.positions.size(), 24u);
    EXPECT_EQ(hard.result.sharpEdges, 12u);
    const Smoothed soft = smoothed(cube(true), 100.0f, true, SmoothFanBuilder::Fastest, 2);
    EXPECT_EQ(soft.mesh.positions.size(), 8u);
    EXPECT_EQ(soft.result.sharpEdges, 0u);
}

TEST(SmoothReference, CylinderWithHardRims) {
    const MeshArrays mesh = cylinder(24);
    expectAllPathsAgree(mesh, "cylinder");
    // 30 degrees: the side (15 degrees a face) is smooth, the rims hard: 24 rim positions x 2 rims x 2 copies + 2 centres.
    const Smoothed got = smoothed(mesh, 30.0f, true, SmoothFanBuilder::Fastest, 7);
    EXPECT_EQ(got.mesh.positions.size(), 24u * 2 * 2 + 2);
    EXPECT_EQ(got.result.sharpEdges, 48u);
}

TEST(SmoothReference, NonManifoldPieces) { expectAllPathsAgree(nonManifoldPieces(), "non-manifold pieces"); }
