// Per-triangle material slots: where a mesh gets them (arrays, OBJ usemtl groups, a PLY face's
// material_index), that they stay on their triangles through triangulation and repairs, and the
// scene file's "materials" with its errors.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// Two unit squares side by side in z = 0, each a quad: x in [0, 1] and [1, 2].
const char* kTwoQuadVertices = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\n";

// The slot of the triangle whose centroid lies at x (the squares' triangles are told apart by x).
std::uint32_t slotAtX(const TriangleMesh& mesh, float lo, float hi) {
    EXPECT_TRUE(mesh.materialSlots.empty() || mesh.materialSlots.size() == mesh.triangleCount());
    std::uint32_t slot = UINT32_MAX;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::uvec3 tri = mesh.triangles[t];
        const float x = (mesh.positions[tri.x].x + mesh.positions[tri.y].x + mesh.positions[tri.z].x) / 3.0f;
        if (x < lo || x > hi) continue;
        if (slot != UINT32_MAX) {
            EXPECT_EQ(mesh.slotOf(t), slot) << "triangles of one face differ in slot";
        }
        slot = mesh.slotOf(t);
    }
    return slot;
}

MeshArrays twoTriangles() {
    MeshArrays a;
    a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    a.triangles = {{0, 1, 2}, {1, 3, 2}};
    return a;
}

}  // namespace

TEST(MaterialSlots, ArraysKeepTheirSlotsThroughDegenerateRemoval) {
    MeshArrays a = twoTriangles();
    a.positions.push_back({5, 5, 0});
    a.triangles = {{0, 1, 2}, {0, 1, 1} /* zero area */, {1, 3, 2}, {0, 1, 4}};
    a.materialSlots = {2, 7, 1, 3};
    a.materialNames = {"a", "b", "c", "d"};
    const LoadedMesh loaded = meshFromArrays(a, "slots");
    const TriangleMesh& mesh = *loaded.mesh;
    ASSERT_EQ(mesh.triangleCount(), 3u);
    EXPECT_EQ(mesh.materialSlots, (std::vector<std::uint32_t>{2, 1, 3}));  // the dropped triangle's 7 went with it
    EXPECT_EQ(mesh.slotCount(), 4u);
    EXPECT_EQ(mesh.materialNames.size(), 4u);
}

TEST(MaterialSlots, AllSlotZeroIsTheSameAsNoSlots) {
    MeshArrays a = twoTriangles();
    a.materialSlots = {0, 0};
    const LoadedMesh loaded = meshFromArrays(a, "zeros");
    EXPECT_TRUE(loaded.mesh->materialSlots.empty());
    EXPECT_EQ(loaded.mesh->slotOf(1), 0u);
    EXPECT_EQ(loaded.mesh->slotCount(), 1u);
}

TEST(MaterialSlots, ArraysWithTheWrongSlotCountOrAHugeSlotAreErrors) {
    MeshArrays a = twoTriangles();
    a.materialSlots = {0, 1, 1};
    EXPECT_EQ(errorOf([&] { meshFromArrays(a, "host mesh"); }),
              "host mesh: has 3 material slots for 2 triangles (give one per triangle, or none)");
    a.materialSlots = {0, kMaxMaterialSlots};
    EXPECT_EQ(errorOf([&] { meshFromArrays(a, "host mesh"); }),
              "host mesh: triangle 1 has material slot 65536; slots run from 0 to 65535");
}

TEST(MaterialSlots, ObjUsemtlGroupsAreSlotsInOrderOfFirstUse) {
    TempDir dir;
    // With faces the reader drops (fewer than three distinct corners), which must not shift the slots.
    writeText(dir.file("two.obj"), std::string(kTwoQuadVertices) +
                                       "usemtl red\nf 1 1 2\nf 1 2 3 4\nf 1 2\nusemtl blue paint\nf 2 2 2\nf 2 5 6 3\nf 3 3 -3 -4 4\n");
    const LoadedMesh loaded = loadMesh(dir.file("two.obj"));
    const TriangleMesh& mesh = *loaded.mesh;
    ASSERT_EQ(mesh.triangleCount(), 4u);
    EXPECT_EQ(slotAtX(mesh, 0.0f, 1.0f), 0u);
    EXPECT_EQ(slotAtX(mesh, 1.0f, 2.0f), 1u);
    EXPECT_EQ(mesh.materialNames, (std::vector<std::string>{"red", "blue paint"}));

    // Faces before any usemtl are the unnamed slot 0; a name used again is its first slot again.
    writeText(dir.file("three.obj"), std::string(kTwoQuadVertices) + "v 3 0 0\nv 3 1 0\n" +
                                         "f 1 2 3 4\nusemtl blue\nf 2 5 6 3\nusemtl red\nusemtl blue\nf 5 7 8 6\n");
    const LoadedMesh loadedThree = loadMesh(dir.file("three.obj"));
    const TriangleMesh& three = *loadedThree.mesh;
    EXPECT_EQ(slotAtX(three, 0.0f, 1.0f), 0u);
    EXPECT_EQ(slotAtX(three, 1.0f, 2.0f), 1u);
    EXPECT_EQ(slotAtX(three, 2.0f, 3.0f), 1u);
    EXPECT_EQ(three.materialNames, (std::vector<std::string>{"", "blue"}));

    // No usemtl: no slots.
    writeText(dir.file("plain.obj"), std::string(kTwoQuadVertices) + "f 1 2 3 4\nf 2 5 6 3\n");
    EXPECT_TRUE(loadMesh(dir.file("plain.obj")).mesh->materialSlots.empty());
}

TEST(MaterialSlots, PlyMaterialIndexAsciiAndBinary) {
    TempDir dir;
    const std::string header = "element vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
                               "element face 2\nproperty list uchar int vertex_indices\n";
    writeText(dir.file("ascii.ply"), "ply\nformat ascii 1.0\n" + header + "property int material_index\nend_header\n" +
                                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n4 0 1 2 3 3\n4 1 4 5 2 0\n");
    const LoadedMesh loadedAscii = loadMesh(dir.file("ascii.ply"));
    const TriangleMesh& ascii = *loadedAscii.mesh;
    ASSERT_EQ(ascii.triangleCount(), 4u);
    EXPECT_EQ(slotAtX(ascii, 0.0f, 1.0f), 3u);
    EXPECT_EQ(slotAtX(ascii, 1.0f, 2.0f), 0u);
    EXPECT_TRUE(ascii.materialNames.empty());

    // Binary, with the index as a uchar after another face property the reader skips.
    {
        std::ofstream out(dir.file("binary.ply"), std::ios::binary);
        out << "ply\nformat binary_little_endian 1.0\n" << header << "property uchar material_index\nproperty float quality\nend_header\n";
        const float v[6][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
        out.write(reinterpret_cast<const char*>(v), sizeof v);
        const int faces[2][4] = {{0, 1, 2, 3}, {1, 4, 5, 2}};
        const unsigned char slots[2] = {1, 2};
        for (int f = 0; f < 2; ++f) {
            const unsigned char n = 4;
            const float quality = 0.5f;
            out.write(reinterpret_cast<const char*>(&n), 1);
            out.write(reinterpret_cast<const char*>(faces[f]), sizeof faces[f]);
            out.write(reinterpret_cast<const char*>(&slots[f]), 1);
            out.write(reinterpret_cast<const char*>(&quality), 4);
        }
    }
    const LoadedMesh loadedBinary = loadMesh(dir.file("binary.ply"));
    const TriangleMesh& binary = *loadedBinary.mesh;
    ASSERT_EQ(binary.triangleCount(), 4u);
    EXPECT_EQ(slotAtX(binary, 0.0f, 1.0f), 1u);
    EXPECT_EQ(slotAtX(binary, 1.0f, 2.0f), 2u);

    writeText(dir.file("negative.ply"), "ply\nformat ascii 1.0\n" + header + "property int material_index\nend_header\n" +
                                            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n4 0 1 2 3 -1\n4 1 4 5 2 0\n");
    const std::string error = errorOf([&] { loadMesh(dir.file("negative.ply")); });
    EXPECT_NE(error.find("negative.ply: face 0 (of 2): material_index '-1'"), std::string::npos) << error;
}

namespace {

const char* kTwoMaterials = R"({"objects": [{"mesh": "two.obj", "materials": [
    {"diffuseColor": [1, 0, 0], "specularColor": [1, 1, 1]}, {"diffuseColor": [0, 0, 1], "shininess": 4}]}]})";

}  // namespace

TEST(MaterialSlots, SceneMaterialsAreReadPerSlot) {
    const SceneDescription d = parseSceneDescription(kTwoMaterials, "scene.json");
    const SceneObject& object = d.scene.objects.at(0);
    ASSERT_EQ(object.materials.size(), 2u);
    EXPECT_EQ(object.materialFor(0).diffuseColor, glm::vec3(1, 0, 0));
    EXPECT_EQ(object.materialFor(1).diffuseColor, glm::vec3(0, 0, 1));
    EXPECT_EQ(object.materialFor(1).shininess, 4.0f);
    EXPECT_EQ(object.material.diffuseColor, glm::vec3(1, 0, 0));  // the first, for readers of the one material
    EXPECT_EQ(d.ignoredKeys, (std::vector<std::string>{"objects[0].materials[0].specularColor"}));

    SceneObject single;
    single.material.diffuseColor = glm::vec3(0.5f);
    EXPECT_EQ(single.materialFor(3).diffuseColor, glm::vec3(0.5f));  // no list: one material for every slot
}

TEST(MaterialSlots, SceneMaterialErrorsNameTheKey) {
    auto parseError = [](const std::string& json) { return errorOf([&] { parseSceneDescription(json, "scene.json"); }); };
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "m.ply", "material": {}, "materials": [{}]}]})"),
              "scene.json: objects[0].materials: give either \"material\" (one for the whole mesh) or \"materials\" (one per slot), not both");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "m.ply", "materials": []}]})"),
              "scene.json: objects[0].materials: expected a non-empty array of materials (one per slot), got an array of 0");
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "m.ply", "materials": [{}, {"colour": [1, 0, 0]}]}]})").rfind(
                  "scene.json: objects[0].materials[1].colour: unknown key", 0),
              0u);
    EXPECT_EQ(parseError(R"({"objects": [{"mesh": "m.ply", "materials": [{}, {"diffuseColor": 1}]}]})").rfind(
                  "scene.json: objects[0].materials[1].diffuseColor: expected an array of 3 numbers", 0),
              0u);
}

TEST(MaterialSlots, ASlotBeyondTheListIsAValidationError) {
    TempDir dir;
    writeText(dir.file("two.obj"), std::string(kTwoQuadVertices) + "usemtl red\nf 1 2 3 4\nusemtl blue\nf 2 5 6 3\n");
    writeText(dir.file("scene.json"), R"({"objects": [{"mesh": "two.obj", "materials": [{"diffuseColor": [1, 0, 0]}]}]})");
    const Scene scene = loadSceneFile(dir.file("scene.json")).scene;
    const std::string error = errorOf([&] { validateScene(scene); });
    EXPECT_NE(error.find(dir.file("scene.json") + ": objects[0] (" + dir.file("two.obj") + "): triangle "), std::string::npos) << error;
    EXPECT_NE(error.find(" uses material slot 1, but \"materials\" has 1 entry (slots 0 to 0)"), std::string::npos) << error;

    writeText(dir.file("ok.json"), kTwoMaterials);
    EXPECT_EQ(errorOf([&] { validateScene(loadSceneFile(dir.file("ok.json")).scene); }), "");
    // Without a list, any slot takes the one material.
    writeText(dir.file("one.json"), R"({"objects": [{"mesh": "two.obj", "material": {"diffuseColor": [1, 0, 0]}}]})");
    EXPECT_EQ(errorOf([&] { validateScene(loadSceneFile(dir.file("one.json")).scene); }), "");
}
