// glTF files written in code, read through loadMesh (the scene flattened) and loadSceneFile (a
// bare scene): node transforms, normals computed when absent, v turned up, strips and fans,
// sparse accessors, materials and textures, cameras and lights, and the refusals.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

const std::vector<glm::vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

// One triangle mesh with explicit +Z normals, placed by the given nodes (the test adds them).
int triangleMesh(GltfBuilder& b, int material = -1) {
    const int p = b.positions(kTriangle);
    const int n = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    return b.mesh({{"POSITION", p}, {"NORMAL", n}}, -1, material);
}

std::string errorOf(const std::string& path) {
    try {
        loadMesh(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

void expectNear(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, 1e-5f);
    EXPECT_NEAR(a.y, b.y, 1e-5f);
    EXPECT_NEAR(a.z, b.z, 1e-5f);
}

}  // namespace

TEST(Gltf, NodeHierarchyComposesTranslationRotationScaleAndMatrices) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = triangleMesh(b);
    // child: scale 2, then 90 degrees about +Z (quaternion x y z w), then translate (1, 0, 0);
    // parent: translate (0, 0, 5) given as a column-major matrix.
    const double h = std::sqrt(0.5);
    const int child = b.node({{"mesh", mesh}, {"translation", {1, 0, 0}}, {"rotation", {0, 0, h, h}}, {"scale", {2, 2, 2}}});
    const int parent = b.node({{"children", {child}}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}});
    b.scene({parent});
    b.writeGltf(dir.file("t.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("t.gltf"));
    const TriangleMesh& m = *loaded.mesh;
    ASSERT_EQ(m.vertexCount(), 3u);
    expectNear(m.positions[0], {1, 0, 5});
    expectNear(m.positions[1], {1, 2, 5});   // (1,0,0) scaled to (2,0,0), rotated to (0,2,0)
    expectNear(m.positions[2], {-1, 0, 5});  // (0,1,0) -> (0,2,0) -> (-2,0,0)
    expectNear(m.normals[0], {0, 0, 1});
}

TEST(Gltf, TheDefaultSceneIsDrawnAndOtherScenesAreNot) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = triangleMesh(b);
    const int a = b.node({{"mesh", mesh}});
    const int c = b.node({{"mesh", mesh}, {"translation", {0, 0, 3}}});
    b.scene({a});
    b.scene({c});  // the builder makes the last scene the default
    b.writeGltf(dir.file("s.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("s.gltf"));
    ASSERT_EQ(loaded.mesh->vertexCount(), 3u);
    EXPECT_FLOAT_EQ(loaded.mesh->positions[0].z, 3.0f);
}

TEST(Gltf, MissingNormalsAreFlatWithVerticesSplitPerFace) {
    TempDir dir;
    GltfBuilder b;
    // Two triangles sharing an edge at a right angle: (floor in z = 0, wall in x = 0).
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    const int i = b.indices({0, 1, 2, 0, 2, 3});
    b.node({{"mesh", b.mesh({{"POSITION", p}}, i)}});
    b.writeGltf(dir.file("flat.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("flat.gltf"));
    const TriangleMesh& m = *loaded.mesh;
    ASSERT_EQ(m.triangleCount(), 2u);
    ASSERT_EQ(m.vertexCount(), 6u);  // split: no vertex shared between the faces
    for (int k = 0; k < 3; ++k) expectNear(m.normals[m.triangles[0][k]], {0, 0, 1});
    for (int k = 0; k < 3; ++k) expectNear(m.normals[m.triangles[1][k]], {1, 0, 0});
}

TEST(Gltf, TexcoordsTurnVUp) {
    TempDir dir;
    GltfBuilder b;
    const int p = b.positions(kTriangle);
    const int n = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    const int uv = b.vec2s({{0.25f, 0.0f}, {1.0f, 0.125f}, {0.5f, 1.0f}});
    b.node({{"mesh", b.mesh({{"POSITION", p}, {"NORMAL", n}, {"TEXCOORD_0", uv}})}});
    b.writeGlb(dir.file("uv.glb"));
    const LoadedMesh loaded = loadMesh(dir.file("uv.glb"));
    const TriangleMesh& m = *loaded.mesh;
    ASSERT_EQ(m.texcoords.size(), 3u);
    EXPECT_EQ(m.texcoords[0], glm::vec2(0.25f, 1.0f));
    EXPECT_EQ(m.texcoords[1], glm::vec2(1.0f, 0.875f));
    EXPECT_EQ(m.texcoords[2], glm::vec2(0.5f, 0.0f));
}

TEST(Gltf, StripsAndFansBecomeTrianglesFacingTheSameWay) {
    TempDir dir;
    GltfBuilder b;
    // A strip zig-zagging along x and a fan around the origin, both counter-clockwise seen from +Z.
    const int strip = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 2, 0}});
    const int fan = b.positions({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {-1, 1, 1}});
    b.node({{"mesh", b.mesh({{"POSITION", strip}}, -1, -1, 5)}});
    b.node({{"mesh", b.mesh({{"POSITION", fan}}, -1, -1, 6)}});
    b.writeGltf(dir.file("modes.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("modes.gltf"));
    const TriangleMesh& m = *loaded.mesh;
    ASSERT_EQ(m.triangleCount(), 3u + 3u);
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 n = glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]);
        EXPECT_GT(n.z, 0.0f) << "every triangle wound counter-clockwise from +Z";
    }
}

TEST(Gltf, SparseAccessorsReplaceTheirElements) {
    TempDir dir;
    GltfBuilder b;
    const int p = b.positions(kTriangle);
    // Vertex 2 moved from (0, 1, 0) to (0, 3, 0) by a sparse substitution.
    const std::uint32_t which = 2;
    const float value[3] = {0.0f, 3.0f, 0.0f};
    const int indexView = b.bytesView(std::string(reinterpret_cast<const char*>(&which), 4));
    const int valueView = b.bytesView(std::string(reinterpret_cast<const char*>(value), 12));
    b.doc["accessors"][p]["sparse"] = {{"count", 1},
                                       {"indices", {{"bufferView", indexView}, {"componentType", 5125}}},
                                       {"values", {{"bufferView", valueView}}}};
    b.node({{"mesh", b.mesh({{"POSITION", p}})}});
    b.writeGltf(dir.file("sparse.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("sparse.gltf"));
    const TriangleMesh& m = *loaded.mesh;
    bool moved = false;
    for (const glm::vec3& q : m.positions) moved = moved || q == glm::vec3(0, 3, 0);
    EXPECT_TRUE(moved);
}

TEST(Gltf, MaterialsBecomeSlotsWithColoursAndTextures) {
    TempDir dir;
    GltfBuilder b;
    const std::string png = "\x89PNG not really";
    const int image = b.bytesView(png);
    b.doc["images"] = {{{"bufferView", image}, {"mimeType", "image/png"}}, {{"uri", "tex%20a.png"}}};
    b.doc["samplers"] = {{{"wrapS", 33071}, {"wrapT", 33648}}};
    b.doc["textures"] = {{{"source", 0}, {"sampler", 0}}, {{"source", 1}}};
    const int red = b.material({1, 0, 0}, {{"emissiveFactor", {0, 0.5, 0}}});
    b.doc["materials"][red]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    const int blue = b.material({0, 0, 1});
    b.doc["materials"][blue]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 1}};
    b.doc["materials"][blue]["normalTexture"] = {{"index", 1}};
    b.node({{"mesh", triangleMesh(b, red)}});
    b.node({{"mesh", triangleMesh(b, blue)}, {"translation", {0, 0, 1}}});
    b.writeGltf(dir.file("m.gltf"));
    const LoadedMesh loaded = loadMesh(dir.file("m.gltf"));
    const TriangleMesh& m = *loaded.mesh;
    ASSERT_EQ(m.fileMaterials.size(), 2u);
    EXPECT_EQ(m.fileMaterials[0].diffuseColor, glm::vec3(1, 0, 0));
    EXPECT_EQ(m.fileMaterials[0].emissionColor, glm::vec3(0, 0.5f, 0));
    EXPECT_EQ(m.fileMaterials[1].diffuseColor, glm::vec3(0, 0, 1));
    EXPECT_EQ(m.slotOf(0), 0u);
    EXPECT_EQ(m.slotOf(1), 1u);
    const TextureRef& embedded = m.fileMaterials[0].diffuseTexture;
    EXPECT_EQ(embedded.path, dir.file("m.gltf") + "#image0");
    ASSERT_TRUE(embedded.encoded);
    EXPECT_EQ(std::string(embedded.encoded->begin(), embedded.encoded->end()), png);
    EXPECT_EQ(embedded.wrapS, TextureWrap::Clamp);
    EXPECT_EQ(embedded.wrapT, TextureWrap::Mirror);
    const TextureRef& external = m.fileMaterials[1].diffuseTexture;
    EXPECT_EQ(external.path, dir.file("tex a.png"));
    EXPECT_FALSE(external.encoded);
    EXPECT_EQ(external.wrapS, TextureWrap::Repeat);
    bool told = false;
    for (const std::string& w : loaded.warnings) told = told || w.find("normal texture") != std::string::npos;
    EXPECT_TRUE(told) << "the normal texture is reported as unused";
}

TEST(Gltf, ABareSceneTakesTheFileCameraAndLightAndOneObjectPerNode) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = triangleMesh(b);
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "near"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.25}, {"zfar", 50}}}},
                        {{"type", "perspective"}, {"name", "far"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.5}}}}};
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "directional"}, {"color", {1, 0.5, 0.25}}}, {{"type", "point"}}}}}}};
    const int a = b.node({{"mesh", mesh}});
    const int c = b.node({{"mesh", mesh}, {"translation", {2, 0, 0}}, {"scale", {-1, 1, 1}}});  // mirrored
    const int cam0 = b.node({{"camera", 0}, {"translation", {0, 0, 4}}});
    const int cam1 = b.node({{"camera", 1}, {"translation", {0, 0, 9}}});
    // Light 0 looks down: rotated -90 degrees about X, its -Z becomes -Y.
    const double h = std::sqrt(0.5);
    const int light0 = b.node({{"rotation", {-h, 0, 0, h}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    const int light1 = b.node({{"translation", {1, 2, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.scene({a, c, cam0, cam1, light0, light1});
    b.writeGltf(dir.file("scene.gltf"));

    const LoadedScene loaded = loadSceneFile(dir.file("scene.gltf"));
    const Scene& s = loaded.scene;
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[1].model[3], glm::vec4(2, 0, 0, 1));
    expectNear(s.camera.eye, {0, 0, 4});
    EXPECT_NEAR(s.camera.fovy, 0.5 * 180.0 / M_PI, 1e-4);
    EXPECT_FLOAT_EQ(s.camera.near, 0.25f);
    EXPECT_FLOAT_EQ(s.camera.far, 50.0f);
    EXPECT_LT(s.camera.target.z, s.camera.eye.z);  // looking along -Z
    // Directional: w = 0, the direction towards the light (+Y for a light shining down).
    EXPECT_EQ(s.keyLight().seedPosition().w, 0.0f);
    expectNear(glm::vec3(s.keyLight().seedPosition()), {0, 1, 0});
    EXPECT_EQ(s.keyLight().color, glm::vec3(1, 0.5f, 0.25f));
    // Every further light is a fill light (the first stays the key).
    ASSERT_EQ(s.fillLightCount(), 1u);
    EXPECT_EQ(s.lights[1].type, LightType::Point);
    expectNear(s.lights[1].position, {1, 2, 3});
    // The mirrored instance's mesh is wound the other way, so the model matrix turns it back.
    const TriangleMesh& mirrored = *s.objects[1].mesh;
    const glm::vec3 world[3] = {glm::vec3(s.objects[1].model * glm::vec4(mirrored.positions[mirrored.triangles[0].x], 1)),
                                glm::vec3(s.objects[1].model * glm::vec4(mirrored.positions[mirrored.triangles[0].y], 1)),
                                glm::vec3(s.objects[1].model * glm::vec4(mirrored.positions[mirrored.triangles[0].z], 1))};
    EXPECT_GT(glm::cross(world[1] - world[0], world[2] - world[0]).z, 0.0f);

    SceneLoadOptions options;
    options.cameraName = "far";
    const Scene second = loadSceneFile(dir.file("scene.gltf"), options).scene;
    expectNear(second.camera.eye, {0, 0, 9});
    EXPECT_GT(second.camera.far, 9.0f) << "an infinite camera's far plane reaches past the scene";
    options.cameraName = "missing";
    try {
        loadSceneFile(dir.file("scene.gltf"), options);
        FAIL() << "an unknown camera name must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("its cameras: \"near\", \"far\""), std::string::npos) << e.what();
    }
}

TEST(Gltf, RefusalsAreOneLineNamingTheFile) {
    TempDir dir;
    const auto refused = [&](const std::string& name, const GltfBuilder& b, const std::string& expected) {
        b.writeGltf(dir.file(name));
        const std::string error = errorOf(dir.file(name));
        EXPECT_EQ(error.rfind(dir.file(name) + ": ", 0), 0u) << error;
        EXPECT_NE(error.find(expected), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    };
    {
        GltfBuilder b;
        b.node({{"mesh", b.mesh({{"POSITION", b.positions(kTriangle)}}, -1, -1, 0)}});
        refused("points.gltf", b, "no triangles to draw");
    }
    {
        GltfBuilder b;
        triangleMesh(b);
        b.node({{"mesh", 0}});
        b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
        b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
        refused("draco.gltf", b, "KHR_draco_mesh_compression");
    }
    {
        GltfBuilder b;
        const int p = b.positions(kTriangle);
        b.node({{"mesh", b.mesh({{"POSITION", p}}, b.indices({0, 1, 7}))}});
        refused("index.gltf", b, "is 7, past the primitive's 3 vertices");
    }
    {
        GltfBuilder b;
        const int p = b.positions(kTriangle);
        b.doc["accessors"][p]["count"] = 1000;
        b.node({{"mesh", b.mesh({{"POSITION", p}})}});
        refused("bounds.gltf", b, "needs 12000 bytes of buffer view");
    }
    {
        GltfBuilder b;
        const int mesh = triangleMesh(b);
        b.node({{"mesh", mesh}, {"children", {1}}});
        b.node({{"children", {0}}});
        b.scene({0});
        refused("cycle.gltf", b, "cycle");
    }
    {  // tinygltf's own multi-line error, on one line
        TempDir d2;
        writeText(d2.file("bad.gltf"), "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 10, \"uri\": \"missing.bin\"}]}");
        const std::string error = errorOf(d2.file("bad.gltf"));
        EXPECT_EQ(error.rfind(d2.file("bad.gltf") + ": not a readable glTF file: ", 0), 0u) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
}

// As a scene object's mesh, a glTF is placed node by node like a bare glTF scene: one object per
// node, all sharing the one glTF mesh, at the object's transform times the node's, with the
// object's material; names stay those of the file's objects (the object after it keeps object1).
TEST(Gltf, ASceneObjectsGltfIsOneObjectPerNodeSharingItsMesh) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = triangleMesh(b);
    const int mirrored = b.node({{"mesh", mesh}, {"scale", {-1, 1, 1}}});
    b.scene({b.node({{"mesh", mesh}, {"translation", {2, 0, 0}}}), b.node({{"mesh", mesh}, {"translation", {0, 3, 0}}}), mirrored});
    b.writeGltf(dir.file("three.gltf"));
    writeText(dir.file("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeText(dir.file("scene.json"), "{\"objects\": [{\"mesh\": \"three.gltf\", \"translate\": [0, 0, 5], \"material\": {\"diffuseColor\": [1, 0, 0]}},\n"
                                      "             {\"mesh\": \"tri.obj\"}]}\n");
    const Scene scene = loadSceneFile(dir.file("scene.json")).scene;
    ASSERT_EQ(scene.objects.size(), 4u);
    EXPECT_EQ(scene.objects[0].mesh, scene.objects[1].mesh);  // shared, not copied per node
    EXPECT_NE(scene.objects[0].mesh, scene.objects[2].mesh);  // the mirrored node's winding is reversed
    EXPECT_EQ(scene.objects[0].mesh->positions, kTriangle);   // in the mesh's own coordinates
    expectNear(glm::vec3(scene.objects[0].model * glm::vec4(0, 0, 0, 1)), {2, 0, 5});
    expectNear(glm::vec3(scene.objects[1].model * glm::vec4(1, 0, 0, 1)), {1, 3, 5});
    expectNear(glm::vec3(scene.objects[2].model * glm::vec4(1, 0, 0, 1)), {-1, 0, 5});
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(scene.objects[std::size_t(i)].material.diffuseColor, glm::vec3(1, 0, 0));
        EXPECT_EQ(scene.objects[std::size_t(i)].name, "object0");
    }
    EXPECT_EQ(scene.objects[3].name, "object1");
}
