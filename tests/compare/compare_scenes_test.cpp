// The comparison on real scenes through the library: every bundled scene agrees with its raster
// version, shadows are their own class, and a wrong setting on either side is caught.
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"
#include "tracer/compare/compare_report.hpp"
#include <celray/compare.hpp>
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::vector<std::string> bundledScenes() {
    std::vector<std::string> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() + "/scenes"))
        if (entry.path().extension() == ".json") scenes.push_back(entry.path().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

void expectAgreement(const CompareResult& result, const std::string& what) {
    const CompareMetrics& m = result.analysis.metrics;
    // A textured pixel may differ by more (the two back ends' texture filtering): those are the
    // "texture" class, counted beside the ones within a level; an untextured scene has none.
    EXPECT_GE(m.fraction(m.withinOneLevel + m.count(PixelClass::Texture)), 0.999) << what;
    EXPECT_EQ(m.unexplained(), 0u) << what;
    EXPECT_TRUE(result.passed()) << what;
    EXPECT_GT(m.coverageIoU, 0.999) << what;
    EXPECT_GT(m.coveredTrace, m.pixels / 50) << what << ": the scene shows almost nothing";
    // The depth-precision class's float slack covers how far the two depths are apart where both
    // back ends see the same triangle.
    EXPECT_EQ(m.depthBeyondSlack, 0u) << what << ": max |depth delta| " << m.maxDepthDelta / kDepthUnit << " units";
    std::size_t sum = 0;
    for (std::size_t n : m.classCounts) sum += n;
    EXPECT_EQ(sum, m.pixels) << what << ": every pixel has exactly one class";
}

}  // namespace

// The shading agrees pixel for pixel once the two things the raster version does not draw are off:
// shadows and feature lines. With them on, every differing pixel is still explained.
TEST(CompareScenes, EveryBundledSceneMatchesItsRasterVersionWithShadowsAndLinesOff) {
    const std::vector<std::string> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 2u);
    for (const std::string& path : scenes) {
        Scene scene = loadSceneFile(path).scene;
        if (scene.lines.enabled || scene.shadows) {
            const CompareResult asShipped = compare(scene);
            EXPECT_EQ(asShipped.unexplained, 0u) << path << " as shipped (lines " << scene.lines.enabled << ", shadows " << scene.shadows << ")";
        }
        scene.shadows = false;
        scene.lines.enabled = false;
        for (SceneObject& object : scene.objects) object.lines.reset();
        validateScene(scene);
        expectAgreement(compare(scene), path);
    }
}

TEST(CompareScenes, PointLightingAndDirectionalLightsMatchToo) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.image.width = 640;
    scene.image.height = 360;
    scene.toon.lighting = LightingMode::Point;
    expectAgreement(compare(scene), "point lighting");
    scene.keyLight().setSeedPosition(glm::vec4(0.4f, 1.0f, 0.6f, 0.0f));
    expectAgreement(compare(scene), "directional light");
}

TEST(CompareScenes, ExplicitCameraMatricesMatch) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.image.width = 480;
    scene.image.height = 270;
    scene.camera = Camera::fromMatrices(scene.camera.view(), scene.camera.projection(480, 270));
    expectAgreement(compare(scene), "explicit matrices");
}

TEST(CompareScenes, ShadowedPixelsAreTheirOwnClass) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.shadows = true;
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GT(m.count(PixelClass::Shadow), 5000u);  // the objects' shadows on the ground
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
    EXPECT_LT(m.fraction(m.withinOneLevel), 0.999);  // shadows are a real difference in the pixels
}

TEST(CompareScenes, AWrongTracerThresholdIsUnexplained) {
    const Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    Scene wrong = scene;
    wrong.toon.bandThreshold = 0.25f;
    // Classes measure each side against its own thresholds; the pixels between 0.2 and 0.25 are in
    // different bands and near neither side's threshold.
    const CompareResult result = compareScenes(scene, wrong);
    EXPECT_GT(result.analysis.metrics.unexplained(), 500u);
    EXPECT_FALSE(result.passed());
    const auto& confusion = result.analysis.metrics.bandConfusion;
    EXPECT_GT(confusion[int(BandCategory::Mid)][int(BandCategory::Low)], 500u);  // raster mid, traced low
}

TEST(CompareScenes, AMirroredTracedSceneIsUnexplained) {
    const Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    Scene mirrored = scene;
    for (SceneObject& object : mirrored.objects) object.model = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1)) * object.model;
    const CompareResult result = compareScenes(scene, mirrored);
    EXPECT_GT(result.analysis.metrics.unexplained(), 20000u);
    EXPECT_LT(result.analysis.metrics.coverageIoU, 0.99);  // the ground covers most of both pictures
    EXPECT_FALSE(result.passed());
}

TEST(CompareScenes, SamplesAreForcedToOneWithANote) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0), 1.0f, 48, 24), 120, 90);
    scene.image.samples = 3;
    const CompareResult result = compare(scene);
    EXPECT_TRUE(result.passed());
    ASSERT_FALSE(result.run.notes.empty());
    EXPECT_NE(result.run.notes.front().find("one per pixel"), std::string::npos);
}

TEST(CompareScenes, DifferentImageSizesAreRefused) {
    Scene a = sceneWithMesh(makeSphere(glm::vec3(0), 1.0f, 16, 8), 64, 48);
    Scene b = a;
    b.image.width = 65;
    EXPECT_THROW(compareScenes(a, b), Error);
}

TEST(CompareScenes, StagesAreLoggedAndTimed) {
    const Scene scene = sceneWithMesh(makeTorus(glm::vec3(0), 1.0f, 0.4f, 32, 16), 96, 72);
    std::vector<std::string> lines;
    CompareOptions options;
    options.log = [&](const std::string& line) { lines.push_back(line); };
    const CompareResult result = compare(scene, options);
    EXPECT_GE(lines.size(), 6u);
    std::vector<std::string> stages;
    for (const auto& [stage, seconds] : result.run.timings) {
        stages.push_back(stage);
        EXPECT_GE(seconds, 0.0);
    }
    for (const char* expected : {"raster context", "raster frame", "raster probe", "bvh", "trace", "analysis"})
        EXPECT_NE(std::find(stages.begin(), stages.end(), expected), stages.end()) << expected;
}

namespace {

// Two unit quads of different colours in the plane y = 0, overlapping by half, seen from above at
// an angle: in the overlap the depth test and the ray both choose by rounding (z-fighting).
Scene coplanarQuads() {
    Scene scene = sceneWithMesh(makeGroundPlane(1.0f, 0.0f, 1), 160, 120);
    SceneObject other = scene.objects.front();
    other.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.8f, 0.0f, 0.6f));
    other.material.diffuseColor = glm::vec3(0.2f, 0.3f, 0.8f);
    scene.objects.push_back(other);
    scene.camera.eye = glm::vec3(0.4f, 2.5f, 3.0f);
    scene.camera.target = glm::vec3(0.4f, 0.0f, 0.3f);
    scene.keyLight().setSeedPosition(glm::vec4(0.3f, 1.0f, 0.2f, 0.0f));
    return scene;
}

}  // namespace

TEST(CompareScenes, CoplanarQuadsOfTwoObjectsAreDepthPrecisionNotUnexplained) {
    const Scene scene = coplanarQuads();
    validateScene(scene);
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GT(m.count(PixelClass::DepthPrecision), 100u) << "the overlap should z-fight";
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
    // Lift the traced blue quad by a millimetre (about 140 depth units here): the tracer always sees
    // it on top, and where the raster's z-fighting shows the red one that is a real disagreement.
    Scene lifted = scene;
    lifted.objects[1].model = glm::translate(lifted.objects[1].model, glm::vec3(0.0f, 1e-3f, 0.0f));
    const CompareResult apart = compareScenes(scene, lifted);
    EXPECT_GT(apart.analysis.metrics.unexplained(), 100u);
    EXPECT_LT(apart.analysis.metrics.count(PixelClass::DepthPrecision), apart.analysis.metrics.unexplained() / 20);
}

TEST(CompareScenes, AWrongTracerCameraIsUnexplainedNotDepthPrecision) {
    const Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    Scene wrong = scene;
    wrong.camera.fovy += 1.0f;
    const CompareResult result = compareScenes(scene, wrong);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GT(m.unexplained(), 5000u);
    EXPECT_FALSE(result.passed());
    // Surfaces that moved are far apart in depth: only where two really meet can depth excuse a pixel.
    EXPECT_LT(m.count(PixelClass::DepthPrecision), m.unexplained() / 20);
}

TEST(CompareScenes, TheReportMeasuresTheWidthOfTheSeedsNVLine) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.image.width = 480;
    scene.image.height = 270;
    const CompareResult result = compare(scene);
    // The seed's line is where N.V is at most the threshold: a band along every outline, wider
    // where the surface turns away slowly. Its widths are numbers of pixels, in order.
    const LineWidthStats& nv = result.lineWidths[0];
    EXPECT_GT(nv.count, 100u);
    EXPECT_GT(nv.median, 0.5);  // about a pixel at this size: the bunny, sphere and torus turn away fast
    EXPECT_LT(nv.median, 10.0);
    EXPECT_LE(nv.p5, nv.median);
    EXPECT_LE(nv.median, nv.p95);
    EXPECT_GT(nv.p5, 0.0);

    const nlohmann::json report = nlohmann::json::parse(reportJson(result));
    ASSERT_TRUE(report.contains("lineWidths"));
    for (const char* series : {"silhouette", "outline", "crease", "depth", "material"}) {
        ASSERT_TRUE(report["lineWidths"].contains(series)) << series;
        const nlohmann::json& w = report["lineWidths"][series];
        for (const char* key : {"count", "median", "p5", "p95", "mean", "rejected"}) EXPECT_TRUE(w.contains(key)) << series << " " << key;
        if (w["count"].get<std::size_t>() == 0) {
            EXPECT_EQ(w["median"].get<double>(), 0.0) << series;
        } else {
            EXPECT_GT(w["p5"].get<double>(), 0.0) << series;
            EXPECT_LE(w["p5"].get<double>(), w["median"].get<double>()) << series;
            EXPECT_LE(w["median"].get<double>(), w["p95"].get<double>()) << series;
        }
    }
    EXPECT_EQ(report["lineWidths"]["silhouette"]["count"].get<std::size_t>(), nv.count);
    EXPECT_DOUBLE_EQ(report["lineWidths"]["silhouette"]["median"].get<double>(), nv.median);
}
