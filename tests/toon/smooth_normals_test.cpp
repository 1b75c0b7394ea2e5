// --weld and --smooth-angle (MeshLoadOptions::weld, ::smoothAngle; the scene's "weld" and
// "smoothAngle"): meshes stored one vertex per corner welded and auto-smoothed, hard creases kept,
// a cube hard at 30 degrees and smooth at 100, UV seams kept, the file's hard edges kept by a weld,
// non-manifold edges sharp, the same bits on any thread count, and bad values refused.
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// Every triangle gets three vertices of its own: how a file split at every face stores a mesh.
MeshArrays splitEveryCorner(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                            const std::vector<glm::vec2>& texcoords = {}) {
    MeshArrays out;
    for (const glm::uvec3& t : triangles) {
        const auto base = std::uint32_t(out.positions.size());
        for (int k = 0; k < 3; ++k) {
            out.positions.push_back(positions[t[k]]);
            if (!texcoords.empty()) out.texcoords.push_back(texcoords[t[k]]);
        }
        out.triangles.emplace_back(base, base + 1, base + 2);
    }
    return out;
}

constexpr int kSides = 24;  // 15 degrees between neighbouring side faces

// A closed cylinder of radius 1 from z = -1 to z = 1: side quads (two triangles each) and caps
// fanned from their centres. With `seamTexcoords` the side has u = segment / sides, so the seam
// at angle 0 has u = 0 on one side and u = 1 on the other (kSides + 1 columns of vertices).
void cylinder(std::vector<glm::vec3>& positions, std::vector<glm::uvec3>& triangles, std::vector<glm::vec2>* texcoords) {
    const int columns = kSides + 1;
    for (int i = 0; i < columns; ++i) {
        const float a = 2.0f * 3.14159265f * float(i % kSides) / float(kSides);
        for (const float z : {-1.0f, 1.0f}) {
            positions.emplace_back(std::cos(a), std::sin(a), z);
            if (texcoords) texcoords->emplace_back(float(i) / float(kSides), z > 0.0f ? 1.0f : 0.0f);
        }
    }
    for (int i = 0; i < kSides; ++i) {
        const std::uint32_t b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * (i + 1), t1 = 2 * (i + 1) + 1;
        triangles.emplace_back(b0, b1, t1);
        triangles.emplace_back(b0, t1, t0);
    }
    const auto bottom = std::uint32_t(positions.size());
    positions.emplace_back(0.0f, 0.0f, -1.0f);
    const auto top = std::uint32_t(positions.size());
    positions.emplace_back(0.0f, 0.0f, 1.0f);
    if (texcoords) texcoords->resize(positions.size(), glm::vec2(0.5f));
    for (int i = 0; i < kSides; ++i) {
        triangles.emplace_back(bottom, 2 * (i + 1), 2 * i);
        triangles.emplace_back(top, 2 * i + 1, 2 * (i + 1) + 1);
    }
}

MeshLoadOptions weldAndSmooth(float degrees) {
    MeshLoadOptions options;
    options.weld = true;
    options.smoothAngle = degrees;
    return options;
}

// A unit cube stored as 6 faces of 4 vertices (two triangles each), outward.
MeshArrays cube24() {
    MeshArrays out;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis)
        for (const float sign : {-1.0f, 1.0f}) {
            const glm::vec3 n = axes[axis] * sign;
            const glm::vec3 u = axes[(axis + 1) % 3], v = axes[(axis + 2) % 3] * sign;
            const auto base = std::uint32_t(out.positions.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                out.positions.push_back(n + u * c.x + v * c.y);
                out.normals.push_back(n);
            }
            out.triangles.emplace_back(base, base + 1, base + 2);
            out.triangles.emplace_back(base, base + 2, base + 3);
        }
    return out;
}

// Distinct normals per distinct position.
std::map<std::tuple<float, float, float>, std::set<std::tuple<float, float, float>>> normalsAtPositions(const TriangleMesh& mesh) {
    std::map<std::tuple<float, float, float>, std::set<std::tuple<float, float, float>>> out;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const glm::vec3 p = mesh.positions[v], n = mesh.normals[v];
        out[{p.x, p.y, p.z}].insert({n.x, n.y, n.z});
    }
    return out;
}

}  // namespace

TEST(SmoothNormals, SplitCylinderIsSmoothAcrossTheSideAndHardAtTheCaps) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    cylinder(positions, triangles, nullptr);
    const LoadedMesh loaded = meshFromArrays(splitEveryCorner(positions, triangles), "cylinder", weldAndSmooth(30.0f));
    const TriangleMesh& mesh = *loaded.mesh;
    // Each rim position keeps two vertices (side and cap: the crease), each cap centre one.
    EXPECT_EQ(mesh.vertexCount(), std::size_t(4 * kSides + 2));
    const auto atPositions = normalsAtPositions(mesh);
    for (const auto& [p, normals] : atPositions) {
        const glm::vec3 position(std::get<0>(p), std::get<1>(p), std::get<2>(p));
        const bool centre = position.x == 0.0f && position.y == 0.0f;
        ASSERT_EQ(normals.size(), centre ? 1u : 2u) << position.x << " " << position.y << " " << position.z;
    }
    // Across a soft side edge both triangles use the same vertex, so the normals are equal on both
    // sides; the side's normal is radial (angle weighting gives each side quad 90 degrees at its corner).
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.positions[mesh.triangles[t][k]], n = mesh.normals[mesh.triangles[t][k]];
            const glm::vec3 a = mesh.positions[mesh.triangles[t].x], b = mesh.positions[mesh.triangles[t].y],
                            c = mesh.positions[mesh.triangles[t].z];
            const bool cap = a.z == b.z && b.z == c.z;
            if (cap) {
                EXPECT_EQ(n, glm::vec3(0.0f, 0.0f, a.z > 0.0f ? 1.0f : -1.0f));
            } else {
                EXPECT_NEAR(n.x, p.x, 1e-5f);
                EXPECT_NEAR(n.y, p.y, 1e-5f);
                EXPECT_NEAR(n.z, 0.0f, 1e-6f);
            }
        }
    }
}

TEST(SmoothNormals, WithoutAWeldTheSplitCylinderStaysFaceted) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    cylinder(positions, triangles, nullptr);
    MeshLoadOptions recompute;
    recompute.recomputeNormals = true;
    const LoadedMesh plain = meshFromArrays(splitEveryCorner(positions, triangles), "cylinder", recompute);
    EXPECT_EQ(plain.mesh->vertexCount(), 3 * triangles.size());  // nothing shared: each corner its face's normal
    recompute.weld = true;
    const LoadedMesh welded = meshFromArrays(splitEveryCorner(positions, triangles), "cylinder", recompute);
    EXPECT_EQ(welded.mesh->vertexCount(), std::size_t(2 * kSides + 2));  // one per position: smooth everywhere
}

TEST(SmoothNormals, CubeStaysHardAt30AndTurnsSmoothAt100) {
    const LoadedMesh hard = meshFromArrays(cube24(), "cube", weldAndSmooth(30.0f));
    ASSERT_EQ(hard.mesh->vertexCount(), 24u);
    const MeshArrays reference = cube24();
    for (std::size_t t = 0; t < hard.mesh->triangleCount(); ++t)
        for (int k = 0; k < 3; ++k)  // exactly its face's normal
            EXPECT_EQ(hard.mesh->normals[hard.mesh->triangles[t][k]], reference.normals[reference.triangles[t][k]]);
    const LoadedMesh smooth = meshFromArrays(cube24(), "cube", weldAndSmooth(100.0f));
    ASSERT_EQ(smooth.mesh->vertexCount(), 8u);
    for (std::size_t v = 0; v < 8; ++v) {
        const glm::vec3 expected = glm::normalize(smooth.mesh->positions[v]);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(smooth.mesh->normals[v][c], expected[c], 1e-6f);
    }
}

TEST(SmoothNormals, AngleIsMeasuredBetweenFaceNormals) {
    // Two squares folded along x = 0 by 40 degrees between their normals.
    const float fold = glm::radians(40.0f);
    MeshArrays fan;
    fan.positions = {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, 1, 0}, {std::cos(fold), 0, std::sin(fold)}, {std::cos(fold), 1, std::sin(fold)}};
    fan.triangles = {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}};
    for (const auto& [degrees, vertices] : {std::pair<float, std::size_t>{39.0f, 8}, {41.0f, 6}}) {
        const LoadedMesh m = meshFromArrays(fan, "fold", weldAndSmooth(degrees));
        EXPECT_EQ(m.mesh->vertexCount(), vertices) << degrees;
    }
}

TEST(SmoothNormals, WeldKeepsTheFilesHardEdgesUnlessNormalsAreRemade) {
    MeshLoadOptions weldOnly;
    weldOnly.weld = true;
    const LoadedMesh kept = meshFromArrays(cube24(), "cube", weldOnly);
    EXPECT_EQ(kept.mesh->vertexCount(), 24u);  // the file's normals differ at every corner
    EXPECT_TRUE(kept.mesh->stats.normalsFromFile);
    weldOnly.recomputeNormals = true;
    const LoadedMesh remade = meshFromArrays(cube24(), "cube", weldOnly);
    EXPECT_EQ(remade.mesh->vertexCount(), 8u);
    EXPECT_FALSE(remade.mesh->stats.normalsFromFile);
}

TEST(SmoothNormals, TexcoordSeamsSurviveTheWeldAndStaySmooth) {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    std::vector<glm::vec2> uv;
    cylinder(positions, triangles, &uv);
    MeshLoadOptions weldOnly;
    weldOnly.weld = true;
    weldOnly.recomputeNormals = true;
    const LoadedMesh welded = meshFromArrays(splitEveryCorner(positions, triangles, uv), "cylinder", weldOnly);
    ASSERT_EQ(welded.mesh->texcoords.size(), welded.mesh->vertexCount());
    // One vertex per (position, u, v) the input had: the seam's column twice.
    EXPECT_EQ(welded.mesh->vertexCount(), positions.size());
    // The seam's two columns have one normal: summed over the faces at the position.
    const auto atPositions = normalsAtPositions(*welded.mesh);
    EXPECT_EQ(atPositions.size(), positions.size() - 2);  // the seam's column is one column of positions
    for (const auto& [p, normals] : atPositions) EXPECT_EQ(normals.size(), 1u);
    const LoadedMesh smooth = meshFromArrays(splitEveryCorner(positions, triangles, uv), "cylinder", weldAndSmooth(30.0f));
    const TriangleMesh& mesh = *smooth.mesh;
    std::size_t seamVertices = 0;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        if (mesh.positions[v].x != 1.0f || mesh.positions[v].y != 0.0f || mesh.normals[v].z != 0.0f) continue;
        ++seamVertices;
        // Smooth across the seam: the topology is that of the positions, so both sides get the radial normal.
        EXPECT_NEAR(mesh.normals[v].x, 1.0f, 1e-6f);
        EXPECT_TRUE(mesh.texcoords[v].x == 0.0f || mesh.texcoords[v].x == 1.0f);
    }
    EXPECT_EQ(seamVertices, 4u);  // bottom and top, u = 0 and u = 1
}

TEST(SmoothNormals, NonManifoldEdgesStaySharp) {
    // Three squares on one edge (x = 0): a fin on a flat sheet, each half two triangles.
    MeshArrays fin;
    // The right half is tilted: at 180 degrees it would be smooth with the left, were the edge manifold.
    fin.positions = {{0, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, 1, 0}, {1, 0, 0.5f}, {1, 1, 0.5f}, {0, 0, 1}, {0, 1, 1}};
    fin.triangles = {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}, {0, 7, 1}, {0, 6, 7}};
    const LoadedMesh m = meshFromArrays(fin, "fin", weldAndSmooth(180.0f));
    for (std::size_t t = 0; t < m.mesh->triangleCount(); ++t) {
        const glm::uvec3 tri = m.mesh->triangles[t];
        const glm::vec3 face = glm::normalize(glm::cross(m.mesh->positions[tri.y] - m.mesh->positions[tri.x],
                                                         m.mesh->positions[tri.z] - m.mesh->positions[tri.x]));
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.mesh->normals[tri[k]][c], face[c], 1e-6f) << t;
    }
}

TEST(SmoothNormals, SameBitsOnOneThreadAndOnMany) {
    TriangleMesh sphere = makeSphereWithTriangles(200000);
    for (std::size_t v = 0; v < sphere.positions.size(); ++v)  // bumps, so some edges are sharp at 10 degrees
        sphere.positions[v] *= 1.0f + 0.05f * float((v * 2654435761u) % 7) / 7.0f;
    const auto run = [&](int threads) {
        tbb::task_arena arena(threads);
        LoadedMesh out;
        arena.execute([&] { out = meshFromArrays(splitEveryCorner(sphere.positions, sphere.triangles), "sphere", weldAndSmooth(10.0f)); });
        return out;
    };
    const LoadedMesh one = run(1), many = run(8);
    EXPECT_GT(one.mesh->vertexCount(), sphere.positions.size());  // some split
    EXPECT_LT(one.mesh->vertexCount(), 3 * sphere.triangles.size());
    EXPECT_EQ(one.mesh->positions, many.mesh->positions);
    EXPECT_EQ(one.mesh->normals, many.mesh->normals);
    EXPECT_EQ(one.mesh->triangles, many.mesh->triangles);
}

TEST(SmoothNormals, WusonRendersSmoothAfterTheWeld) {
    const std::string path = CELRAY_ASSIMP_MODELS "/PLY/Wuson.ply";
    const auto meanNormalsPerPosition = [&](const MeshLoadOptions& options) {
        const LoadedMesh m = loadMesh(path, options);
        const auto at = normalsAtPositions(*m.mesh);
        std::size_t normals = 0;
        for (const auto& [p, set] : at) normals += set.size();
        return double(normals) / double(at.size());
    };
    const double faceted = meanNormalsPerPosition(MeshLoadOptions{});
    MeshLoadOptions recompute;
    recompute.weld = true;
    recompute.recomputeNormals = true;
    const double welded = meanNormalsPerPosition(recompute);
    const double smooth = meanNormalsPerPosition(weldAndSmooth(30.0f));
    EXPECT_GT(faceted, 3.0);
    EXPECT_EQ(welded, 1.0);  // one vertex, one normal per position
    EXPECT_LT(smooth, 1.5);
}

TEST(SmoothNormals, BadAnglesAreRefused) {
    for (const float bad : {-1.0f, 180.5f, std::numeric_limits<float>::quiet_NaN()}) {
        const std::string e = errorOf([&] { meshFromArrays(cube24(), "cube", weldAndSmooth(bad)); });
        EXPECT_NE(e.find("cube: smooth angle"), std::string::npos) << e;
        EXPECT_NE(e.find("0 to 180"), std::string::npos) << e;
    }
    for (const float good : {0.0f, 180.0f}) EXPECT_EQ(errorOf([&] { meshFromArrays(cube24(), "cube", weldAndSmooth(good)); }), "");
}

TEST(SmoothNormalsScene, KeysAreStrictAndNameThemselves) {
    const auto parse = [](const std::string& extra) {
        return errorOf([&] { parseSceneDescription("{\"objects\": [{\"mesh\": \"a.obj\"" + extra + "}]}", "s.json"); });
    };
    EXPECT_EQ(parse(", \"weld\": true, \"smoothAngle\": 30"), "");
    for (const char* bad : {", \"smoothAngle\": -1", ", \"smoothAngle\": 180.5", ", \"smoothAngle\": \"30\"", ", \"smoothAngle\": null"}) {
        const std::string e = parse(bad);
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
        EXPECT_NE(e.find("s.json"), std::string::npos) << e;
        EXPECT_NE(e.find("objects[0].smoothAngle"), std::string::npos) << bad << ": " << e;
    }
    const std::string e = parse(", \"weld\": 1");
    EXPECT_NE(e.find("objects[0].weld"), std::string::npos) << e;
    const SceneDescription d = parseSceneDescription(
        "{\"objects\": [{\"mesh\": \"a.obj\", \"weld\": false, \"smoothAngle\": 45}, {\"mesh\": \"a.obj\"}]}", "s.json");
    ASSERT_EQ(d.weld.size(), 2u);
    EXPECT_EQ(d.weld[0], std::optional<bool>(false));
    EXPECT_EQ(d.smoothAngle[0], std::optional<float>(45.0f));
    EXPECT_FALSE(d.weld[1].has_value());
    EXPECT_FALSE(d.smoothAngle[1].has_value());
}

TEST(SmoothNormalsScene, ObjectKeysOverrideTheOptionsAndSplitTheSharedMesh) {
    TempDir dir;
    MeshArrays c = cube24();
    TriangleMesh mesh;
    mesh.positions = c.positions;
    mesh.triangles = c.triangles;
    mesh.normals = c.normals;
    writePly(dir.file("cube.ply"), mesh);
    writeText(dir.file("s.json"), R"({"objects": [
        {"mesh": "cube.ply"},
        {"mesh": "cube.ply", "weld": false},
        {"mesh": "cube.ply", "smoothAngle": 100},
        {"mesh": "cube.ply"}]})");
    SceneLoadOptions options;
    options.weld = true;
    options.recomputeNormals = true;
    const Scene scene = loadScene(dir.file("s.json"), options);
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[0].mesh, scene.objects[3].mesh);  // the same settings: loaded once
    EXPECT_NE(scene.objects[0].mesh, scene.objects[1].mesh);
    EXPECT_EQ(scene.objects[0].mesh->vertexCount(), 8u);   // welded by the option
    EXPECT_EQ(scene.objects[1].mesh->vertexCount(), 24u);  // "weld": false wins
    EXPECT_EQ(scene.objects[2].mesh->vertexCount(), 8u);   // welded, smooth at 100 degrees
    options.smoothAngle = 30.0f;
    const Scene hard = loadScene(dir.file("s.json"), options);
    EXPECT_EQ(hard.objects[0].mesh->vertexCount(), 24u);  // the option's 30 degrees: hard
    EXPECT_EQ(hard.objects[2].mesh->vertexCount(), 8u);   // the object's 100 wins
}
