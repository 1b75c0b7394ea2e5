// OBJ files as modelling tools write them, through both back ends: the flat cube with 8 positions
// and one normal per face renders each visible face in its own toon band (it once rendered as one
// blob: a vertex kept one of its three normals), and one OBJ with two MTL materials shows both.
#include <map>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/shading/toon_shading.hpp"
#include <celray/compare.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/raster.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 160, kHeight = 120;

const char* kFlatCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
    "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
    "f 2//4 3//4 7//4 6//4\nf 3//5 4//5 8//5 7//5\nf 4//6 1//6 5//6 8//6\n";

// N.L for the faces +y, +z, +x: 0.975 (highlight, over 0.97), 0.21 (mid, over 0.2), 0.07 (low).
const glm::vec4 kSeparatingLight(0.07f, 0.975f, 0.21f, 0.0f);

Scene flatCubeScene(const TempDir& dir) {
    writeText(dir.file("cube.obj"), kFlatCube);
    Scene scene = sceneWithMesh(*loadMesh(dir.file("cube.obj")).mesh, kWidth, kHeight);
    scene.camera.eye = glm::vec3(2.2f, 1.9f, 2.6f);
    scene.camera.target = glm::vec3(0.5f);
    scene.camera.near = 0.1f;
    scene.camera.far = 20.0f;
    scene.keyLight().setSeedPosition(kSeparatingLight);
    validateScene(scene);
    return scene;
}

// Per visible face (its normal's axis, 0 x, 1 y, 2 z), how often each 8-bit colour appears.
using FaceColours = std::map<int, std::map<std::uint32_t, std::size_t>>;

int faceOf(const TriangleMesh& mesh, std::uint32_t triangle) {
    const glm::vec3 n = mesh.normals[mesh.triangles[triangle].x];
    return n.x > 0.5f ? 0 : n.y > 0.5f ? 1 : n.z > 0.5f ? 2 : -1;
}

std::uint32_t packed(const std::uint8_t* p) { return std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]; }

// Each face one colour (allowing its antialiased rim) and the three faces' colours all different.
void expectAFaceABand(const FaceColours& faces, const char* what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(faces.size(), 3u);
    std::vector<std::uint32_t> dominant;
    for (const auto& [face, colours] : faces) {
        std::size_t total = 0, best = 0;
        std::uint32_t colour = 0;
        for (const auto& [c, n] : colours) {
            total += n;
            if (n > best) best = n, colour = c;
        }
        EXPECT_GT(total, 400u) << "face " << face;
        EXPECT_GT(double(best), 0.97 * double(total)) << "face " << face << " is not one band";
        dominant.push_back(colour);
    }
    EXPECT_NE(dominant[0], dominant[1]);
    EXPECT_NE(dominant[1], dominant[2]);
    EXPECT_NE(dominant[0], dominant[2]);
}

}  // namespace

TEST(ObjFileCompare, FlatCubeFacesTakeTheirOwnBandsTraced) {
    TempDir dir;
    const Scene scene = flatCubeScene(dir);
    const Framebuffer fb = renderScene(scene);
    const Image8 image = toImage8(fb.image());
    const TriangleMesh& mesh = *scene.objects[0].mesh;
    FaceColours faces;
    std::map<int, std::map<ToonBand, std::size_t>> bands;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const auto& record = fb.records[fb.index(x, y)];
            if (record.object == kNoHit) continue;
            const int face = faceOf(mesh, record.primitive);
            ASSERT_GE(face, 0) << "a face turned away from the camera is visible";
            ++faces[face][packed(image.at(x, y))];
            ++bands[face][bandOf(glm::dot(glm::vec3(kSeparatingLight), glm::vec3(face == 0, face == 1, face == 2)) /
                                     glm::length(glm::vec3(kSeparatingLight)),
                                 scene.toon)];
        }
    expectAFaceABand(faces, "trace");
    EXPECT_EQ(bands[0].begin()->first, ToonBand::Low);
    EXPECT_EQ(bands[1].begin()->first, ToonBand::Highlight);
    EXPECT_EQ(bands[2].begin()->first, ToonBand::Mid);
}

TEST(ObjFileCompare, FlatCubeFacesTakeTheirOwnBandsRasterised) {
    TempDir dir;
    const Scene scene = flatCubeScene(dir);
    const Image8 image = toImage8(renderRaster(scene));
    RasterOptions options;
    options.probe = true;
    raster::RasterRenderer renderer(scene, options);
    const raster::RasterProbe probe = renderer.renderProbe();
    const TriangleMesh& mesh = *scene.objects[0].mesh;
    FaceColours faces;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = std::size_t(y) * kWidth + std::size_t(x);
            if (probe.object[i] == kNoHit) continue;
            const int face = faceOf(mesh, probe.primitive[i]);
            ASSERT_GE(face, 0);
            ++faces[face][packed(image.at(x, y))];
        }
    expectAFaceABand(faces, "raster");
}

TEST(ObjFileCompare, FlatCubeBackEndsAgree) {
    TempDir dir;
    const CompareResult result = compare(flatCubeScene(dir));
    EXPECT_EQ(result.analysis.metrics.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
}

TEST(ObjFileCompare, TwoMtlMaterialsInOneObjShowBothColours) {
    TempDir dir;
    writeText(dir.file("two.mtl"), "newmtl red\nKa 0.1 0 0\nKd 0.9 0.1 0.1\nnewmtl blue\nKa 0 0 0.1\nKd 0.1 0.1 0.9\n");
    writeText(dir.file("two.obj"), "mtllib two.mtl\nv -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
                                   "usemtl red\nf 1 2 3 4\nusemtl blue\nf 2 5 6 3\n");
    writeText(dir.file("scene.json"), "{\"image\": {\"width\": 160, \"height\": 120}, \"camera\": {\"eye\": [0, 0, 4], \"target\": [0, 0, 0]},"
                                      " \"light\": {\"position\": [0, 0.5, 6, 1]}, \"objects\": [{\"mesh\": \"two.obj\"}]}");
    const LoadedScene loaded = loadSceneFile(dir.file("scene.json"));
    EXPECT_TRUE(loaded.warnings.empty());
    const Scene& scene = loaded.scene;
    ASSERT_EQ(scene.objects[0].materials.size(), 2u);
    const Image8 traced = toImage8(renderScene(scene).image());
    const Image8 raster = toImage8(renderRaster(scene));
    for (const Image8* image : {&traced, &raster}) {
        SCOPED_TRACE(image == &traced ? "trace" : "raster");
        const std::uint8_t* left = image->at(kWidth / 2 - 15, kHeight / 2);
        const std::uint8_t* right = image->at(kWidth / 2 + 15, kHeight / 2);
        EXPECT_GT(left[0], 40);
        EXPECT_GT(left[0], 4 * left[2]);
        EXPECT_GT(right[2], 40);
        EXPECT_GT(right[2], 4 * right[0]);
    }
    EXPECT_EQ(compare(scene).analysis.metrics.unexplained(), 0u);
}
