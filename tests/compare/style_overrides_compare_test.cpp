// Toon models of an object's or a material's own on the raster back end: its draws switch the
// model's uniforms, so the raster image agrees with the traced one (issue 23 item 4).
#include <gtest/gtest.h>

#include <celray/compare.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/raster.hpp>
#include <celray/scene_validation.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 320, kHeight = 200;

// A ground plane (object 0) and two spheres standing on it under cel; sphere 1 has its own
// model (two colour bands, no rim), sphere 2's second slot (its right half) another (soft's).
Scene groundAndSpheres(bool overrides) {
    Scene scene = sceneWithMesh(makeGroundPlane(40.0f, 0.0f, 8), kWidth, kHeight);
    for (float x : {-1.3f, 1.3f}) {
        SceneObject sphere;
        TriangleMesh mesh = makeSphere(glm::vec3(x, 1.0f, 0.0f), 1.0f, 48, 24);
        mesh.materialSlots.resize(mesh.triangles.size());
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) mesh.materialSlots[t] = mesh.positions[mesh.triangles[t][0]].x > x ? 1u : 0u;
        sphere.mesh = std::make_shared<TriangleMesh>(mesh);
        sphere.materials = {Material{}, Material{}};
        sphere.materials[1].diffuseColor = glm::vec3(0.2f, 0.5f, 0.8f);
        sphere.material = sphere.materials[0];
        scene.objects.push_back(sphere);
    }
    scene.camera.eye = glm::vec3(0.0f, 1.6f, 6.0f);
    scene.camera.target = glm::vec3(0.0f, 0.8f, 0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 100.0f;
    scene.keyLight().setSeedPosition(glm::vec4(3.0f, 8.0f, 6.0f, 1.0f));
    scene.toon = presetByName("cel");
    scene.lines.enabled = false;  // the shading alone
    if (overrides) {
        ToonModel own = *scene.toon.model;
        own.bands = {ToonModelBand{0.0f, true, glm::vec3(0.1f, 0.1f, 0.4f), 1.0f}, ToonModelBand{0.5f, true, glm::vec3(0.9f, 0.8f, 0.2f), 1.0f}};
        own.rim.enabled = false;
        scene.objects[1].toon = own;
        scene.objects[2].materials[1].toon = *presetByName("soft").model;
    }
    validateScene(scene);
    return scene;
}

}  // namespace

TEST(StyleOverridesCompare, RasterDrawsEachObjectsAndMaterialsOwnModelAsTheTracerDoes) {
    const Scene scene = groundAndSpheres(true);
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    std::printf("within one level %.5f, unexplained %zu\n", m.fraction(m.withinOneLevel), m.unexplained());
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.999);  // measured 0.99997
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
    // The raster image does change where the overrides are, and nowhere else.
    const Image8 plain = toImage8(renderRaster(groundAndSpheres(false))), styled = toImage8(renderRaster(scene));
    ASSERT_EQ(plain.pixels.size(), styled.pixels.size());
    int changedLeft = 0, changedRight = 0, changedGround = 0;
    const Framebuffer traced = renderScene(scene);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t k = (std::size_t(y) * kWidth + std::size_t(x)) * 3;
            const bool changed = plain.pixels[k] != styled.pixels[k] || plain.pixels[k + 1] != styled.pixels[k + 1] ||
                                 plain.pixels[k + 2] != styled.pixels[k + 2];
            const std::uint32_t object = traced.records[std::size_t(y) * kWidth + std::size_t(x)].object;
            changedGround += changed && object == 0;
            changedLeft += changed && object == 1;
            changedRight += changed && object == 2;
        }
    EXPECT_GT(changedLeft, 2000);
    EXPECT_GT(changedRight, 300);
    EXPECT_LT(changedGround, 40);  // the spheres' own edges over the ground only
}
