// One mesh, two materials: a sphere whose left half is slot 0 (red) and right half slot 1 (blue),
// traced and rasterised, each side in its slot's colour, and the two back ends agreeing.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/raster/raster_renderer.hpp"
#include <celray/compare.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/raster.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 160, kHeight = 120;

// Slot 0 where a triangle's centroid has x < 0, else slot 1 (the sphere's seam sits at x = 0).
TriangleMesh twoSlotSphere() {
    TriangleMesh mesh = makeSphere(glm::vec3(0.0f), 1.0f, 48, 24);
    for (const glm::uvec3& t : mesh.triangles) {
        const float x = mesh.positions[t.x].x + mesh.positions[t.y].x + mesh.positions[t.z].x;
        mesh.materialSlots.push_back(x < 0.0f ? 0u : 1u);
    }
    return mesh;
}

Material colored(const glm::vec3& diffuse) {
    Material m;
    m.diffuseColor = diffuse;
    m.ambientColor = diffuse * 0.1f;
    return m;
}

Scene twoSlotScene() {
    Scene scene = sceneWithMesh(twoSlotSphere(), kWidth, kHeight);
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.keyLight().setSeedPosition(glm::vec4(0.0f, 0.5f, 6.0f, 1.0f));  // in front: both halves lit alike
    scene.objects[0].materials = {colored({0.9f, 0.1f, 0.1f}), colored({0.1f, 0.1f, 0.9f})};
    scene.objects[0].material = scene.objects[0].materials[0];
    validateScene(scene);
    return scene;
}

// Pixels a quarter of the sphere's screen radius left and right of its centre.
constexpr int kLeftX = kWidth / 2 - 12, kRightX = kWidth / 2 + 12, kRowY = kHeight / 2;

void expectRedLeftBlueRight(const glm::vec3& left, const glm::vec3& right, const char* what) {
    SCOPED_TRACE(what);
    EXPECT_GT(left.r, 0.2f);
    EXPECT_GT(left.r, 4.0f * left.b) << left.r << " " << left.b;
    EXPECT_GT(right.b, 0.2f);
    EXPECT_GT(right.b, 4.0f * right.r) << right.r << " " << right.b;
    // Each side is its slot's diffuse colour times one band scale: the ratio of the channels is the material's.
    EXPECT_NEAR(left.g / left.r, 0.1f / 0.9f, 0.02f);
    EXPECT_NEAR(right.g / right.b, 0.1f / 0.9f, 0.02f);
}

glm::vec3 rgb(const Image8& image, int x, int y) {
    const std::uint8_t* p = image.at(x, y);
    return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

}  // namespace

TEST(MaterialSlotsCompare, TracedPixelsTakeTheirSlotsColour) {
    const Framebuffer fb = renderScene(twoSlotScene());
    expectRedLeftBlueRight(glm::vec3(fb.at(kLeftX, kRowY)), glm::vec3(fb.at(kRightX, kRowY)), "trace");
    // Packets on the seam mix both materials; every pixel is one of the two hues or the background.
    std::size_t red = 0, blue = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glm::vec4 c = fb.at(x, y);
            if (fb.records[fb.index(x, y)].object == kNoHit) continue;
            if (c.r > c.b) {
                ++red;
                EXPECT_LT(x, kWidth / 2 + 1) << "red right of the seam at " << x << ", " << y;
            }
            if (c.b > c.r) {
                ++blue;
                EXPECT_GE(x, kWidth / 2 - 1) << "blue left of the seam at " << x << ", " << y;
            }
        }
    EXPECT_GT(red, 1000u);
    EXPECT_GT(blue, 1000u);
}

TEST(MaterialSlotsCompare, RasterPixelsTakeTheirSlotsColourAndTheMeshsTriangleNumbers) {
    const Scene scene = twoSlotScene();
    const Image8 image = toImage8(renderRaster(scene));
    expectRedLeftBlueRight(rgb(image, kLeftX, kRowY), rgb(image, kRightX, kRowY), "raster");

    // The probe names the triangle in the mesh's own numbering, though the upload grouped them by slot.
    RasterOptions options;
    options.probe = true;
    raster::RasterRenderer renderer(scene, options);
    const raster::RasterProbe probe = renderer.renderProbe();
    const Framebuffer fb = renderScene(scene);
    std::size_t both = 0, same = 0;
    for (std::size_t i = 0; i < probe.primitive.size(); ++i) {
        if (probe.object[i] == kNoHit || fb.records[i].object == kNoHit) continue;
        ++both;
        same += probe.primitive[i] == fb.records[i].primitive;
    }
    EXPECT_GT(both, 3000u);
    EXPECT_GT(double(same), 0.98 * double(both));
}

TEST(MaterialSlotsCompare, CompareFindsNothingUnexplained) {
    const CompareResult result = compare(twoSlotScene());
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.999);
    EXPECT_GT(m.coverageIoU, 0.999);
}

TEST(MaterialSlotsCompare, EqualSlotMaterialsRenderAsOneMaterial) {
    // Mixed-material packets gather per lane what the one-material path broadcasts: the same bits.
    Scene slots = twoSlotScene();
    const Material one = colored({0.3f, 0.7f, 0.2f});
    slots.objects[0].materials = {one, one};
    Scene single = slots;
    single.objects[0].materials.clear();
    single.objects[0].material = one;
    const Framebuffer a = renderScene(slots), b = renderScene(single);
    ASSERT_EQ(a.color.size(), b.color.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) differ += a.color[i] != b.color[i];
    EXPECT_EQ(differ, 0u);
    const Image8 ra = toImage8(renderRaster(slots)), rb = toImage8(renderRaster(single));
    EXPECT_EQ(ra.pixels, rb.pixels);
}
