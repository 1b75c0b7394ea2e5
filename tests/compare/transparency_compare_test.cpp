// The material's opacity on the raster back end (toon/raster/transparent_order.hpp): stacked
// panes blend to the over composite of their opaque colours (to the 8-bit framebuffer's rounding
// of each layer), the order matters, the blended pass sorts triangles back to front across
// objects, and raster and trace agree on the default scene with a semi-transparent sphere
// (`compare` explains every pixel).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/pane_scenes.hpp"
#include "tests/support/test_support.hpp"
#include <celray/compare.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/raster.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include "toon/raster/transparent_order.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 96;

Scene panes(const std::vector<Pane>& list) {
    Scene scene = panesFromAbove(list, kSize, true);
    validateScene(scene);
    return scene;
}

glm::vec4 centre(const Image& image) { return image.color[std::size_t(kSize / 2) * kSize + kSize / 2]; }

// The over composite, front to back, of each pane's opaque raster colour at the centre.
glm::vec4 expectedCentre(std::vector<Pane> list) {
    std::sort(list.begin(), list.end(), [](const Pane& a, const Pane& b) { return a.height > b.height; });
    glm::vec3 c(0.0f);
    float through = 1.0f;
    for (const Pane& p : list) {
        Pane opaque = p;
        opaque.opacity = 1.0f;
        c += through * p.opacity * glm::vec3(centre(renderRaster(panes({opaque}))));
        through *= 1.0f - p.opacity;
    }
    return glm::vec4(c, 1.0f - through);
}

const Pane kRed{2.0f, glm::vec3(0.9f, 0.1f, 0.1f), 0.5f};
const Pane kGreen{1.0f, glm::vec3(0.1f, 0.8f, 0.2f), 0.25f};
const Pane kBlue{0.0f, glm::vec3(0.1f, 0.2f, 0.9f), 0.6f};

void expectNear(const glm::vec4& got, const glm::vec4& want, float tolerance, const char* what) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], tolerance) << what << " channel " << k;
}

}  // namespace

TEST(RasterTransparency, StackedPanesBlendToTheOverComposite) {
    // Each blended layer rounds to 8 bits: a level per layer at most.
    expectNear(centre(renderRaster(panes({kRed, kGreen}))), expectedCentre({kRed, kGreen}), 2.5f / 255.0f, "two panes");
    expectNear(centre(renderRaster(panes({kRed, kGreen, kBlue}))), expectedCentre({kRed, kGreen, kBlue}), 3.5f / 255.0f, "three panes");
    // The traced panes agree with the raster ones to the same rounding.
    const Scene three = panes({kBlue, kRed, kGreen});  // the objects' order is not the depth order
    expectNear(centre(render(three)), centre(renderRaster(three)), 3.5f / 255.0f, "trace vs raster");
}

TEST(RasterTransparency, TheOrderOfTheLayersMatters) {
    Pane front = kGreen, back = kRed;
    std::swap(front.height, back.height);
    const glm::vec4 redFirst = centre(renderRaster(panes({kRed, kGreen})));
    const glm::vec4 greenFirst = centre(renderRaster(panes({front, back})));
    expectNear(greenFirst, expectedCentre({front, back}), 2.5f / 255.0f, "swapped");
    EXPECT_GT(redFirst.r - greenFirst.r, 0.05f);
    EXPECT_GT(greenFirst.g - redFirst.g, 0.05f);
    EXPECT_NEAR(redFirst.a, 0.625f, 1.0f / 255.0f);
}

TEST(RasterTransparency, TrianglesAreSortedBackToFrontAcrossObjects) {
    Scene scene = panes({kBlue, kRed, kGreen});
    scene.objects.push_back(scene.objects[0]);
    scene.objects.back().material.opacity = 1.0f;  // opaque: not in the blended pass
    const raster::TransparentOrder order = raster::sortTransparentTriangles(scene, scene.camera.view(), {0, 1, 2, 0}, 3);
    ASSERT_EQ(order.draws.size(), 3u);  // each pane's two triangles are one draw, farthest first
    EXPECT_EQ(order.draws[0].object, 0u);
    EXPECT_EQ(order.draws[1].object, 2u);
    EXPECT_EQ(order.draws[2].object, 1u);
    for (const raster::TransparentDraw& d : order.draws) EXPECT_EQ(d.count, 2u);
    EXPECT_EQ(order.meshTriangles[0].size(), 2u);  // the opaque copy of mesh 0 adds nothing
    EXPECT_FLOAT_EQ(order.draws[2].opacity, 0.5f);
    EXPECT_FALSE(raster::hasTransparency(panes({Pane{0.0f, glm::vec3(1.0f), 1.0f}})));
}

TEST(RasterTransparency, RasterAndTraceAgreeOnTheDefaultSceneWithASemiTransparentSphere) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.image.width = 480;
    scene.image.height = 270;
    scene.objects[2].material.opacity = 0.5f;  // the sphere, in front of the ground
    validateScene(scene);
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.999);  // 0.99999 measured
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_EQ(result.unexplained, 0u);
    std::cout << "default scene, sphere at opacity 0.5: within one level " << m.fraction(m.withinOneLevel) << ", transparent layers "
              << m.count(PixelClass::TransparentLayers) << " of " << m.pixels << "\n";
}

TEST(RasterTransparency, IntersectingPanesAreTheTransparentLayersClassNotUnexplained) {
    // Two panes crossing in an X seen from above at an angle: each triangle lies partly in front
    // of the other, so no order of whole triangles is the per-pixel order on both sides of the
    // crossing line. The tracer composites per pixel; the raster's sort gets one side wrong.
    Scene scene = panes({Pane{0.0f, glm::vec3(0.9f, 0.1f, 0.1f), 0.5f}, Pane{0.0f, glm::vec3(0.1f, 0.2f, 0.9f), 0.5f}});
    scene.objects[0].model = glm::mat4(glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0.8f, 0.6f), glm::vec3(0, -0.6f, 0.8f)));
    scene.objects[1].model = glm::mat4(glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0.8f, -0.6f), glm::vec3(0, 0.6f, 0.8f)));
    scene.image.alpha = false;
    validateScene(scene);
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GT(m.count(PixelClass::TransparentLayers), 100u);
    EXPECT_EQ(m.unexplained(), 0u);
}
