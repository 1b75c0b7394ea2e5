// Orthographic cameras (camera.type "orthographic", camera.size): both back ends draw the same
// picture, the scene file's keys are read and checked, and the rays are parallel (an object's size
// on screen does not change with its distance).
#include <cstddef>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/compare.hpp>
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>
#include <celray/turntable.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

Scene orthographicDefault(int width, int height) {
    Scene scene = loadSceneFile(sourceDir() + "/scenes/default.json").scene;
    scene.image.width = width;
    scene.image.height = height;
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 3.0f;
    validateScene(scene);
    return scene;
}

void expectAgreement(const CompareResult& result, const std::string& what) {
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.999) << what;
    EXPECT_EQ(m.unexplained(), 0u) << what;
    EXPECT_GT(m.coverageIoU, 0.999) << what;
    EXPECT_GT(m.coveredTrace, m.pixels / 20) << what << ": the scene shows almost nothing";
    EXPECT_EQ(m.depthBeyondSlack, 0u) << what << ": max |depth delta| " << m.maxDepthDelta / kDepthUnit << " units";
}

std::size_t covered(const Image& image) {
    std::size_t n = 0;
    for (const glm::vec4& c : image.color) n += c.a > 0.5f;
    return n;
}

}  // namespace

TEST(OrthographicCamera, RasterAndTraceAgree) {
    Scene scene = orthographicDefault(480, 270);
    expectAgreement(compare(scene), "orthographic");
    // A host's own orthographic matrices (Blender's ORTHO camera) take the same path as a matrix camera.
    scene.camera = Camera::fromMatrices(scene.camera.view(), scene.camera.projection(480, 270));
    expectAgreement(compare(scene), "orthographic matrices");
}

TEST(OrthographicCamera, LinesAndShadowsAreExplained) {
    Scene scene = orthographicDefault(480, 270);
    scene.lines.enabled = true;
    scene.shadows = true;
    EXPECT_EQ(compare(scene).unexplained, 0u);
}

TEST(OrthographicCamera, AnObjectKeepsItsSizeOnScreenAtAnyDistance) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 48, 24), 320, 180);
    scene.image.alpha = true;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 5.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.near = 0.1f;
    scene.camera.far = 100.0f;
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 4.0f;
    validateScene(scene);
    const std::size_t near = covered(render(scene));
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 25.0f);
    const std::size_t far = covered(render(scene));
    // A disc of radius 1 in a view 4 high: pi / 16 of the 180 x 180 square's pixels.
    EXPECT_NEAR(double(near), 3.14159265 / 16.0 * 180.0 * 180.0, 0.02 * double(near));
    EXPECT_LE(near > far ? near - far : far - near, near / 200) << near << " vs " << far;
    scene.camera.size = 8.0f;  // twice the view: a quarter of the pixels
    EXPECT_NEAR(double(covered(render(scene))) / double(near), 0.25, 0.02);
}

TEST(OrthographicCamera, TheSceneFileKeysAreReadAndChecked) {
    const TempDir dir;
    auto scene = [&](const std::string& camera) {
        const std::string path = dir.file("ortho.json");
        writeText(path, R"({"objects": [{"mesh": ")" + sourceDir() + R"(/scenes/meshes/sphere.ply"}], )"
                        R"("camera": {"eye": [0, 1, 4], "target": [0, 0, 0], )" + camera + "}}");
        return path;
    };
    const Camera c = loadSceneFile(scene(R"("type": "orthographic", "size": 3.5)")).scene.camera;
    EXPECT_EQ(c.type, CameraType::Orthographic);
    EXPECT_EQ(c.size, 3.5f);
    EXPECT_EQ(loadSceneFile(scene(R"("type": "perspective")")).scene.camera.type, CameraType::Perspective);
    EXPECT_NE(errorOf([&] { loadSceneFile(scene(R"("type": "fisheye")")); }).find("camera.type: 'fisheye': expected perspective or orthographic"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { loadSceneFile(scene(R"("type": 3)")); }).find("camera.type: expected a string"), std::string::npos);
    EXPECT_NE(errorOf([&] { validateScene(loadSceneFile(scene(R"("type": "orthographic", "size": 0)")).scene); }).find("size (an orthographic camera's view height) must be > 0"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { validateScene(loadSceneFile(scene(R"("type": "orthographic", "size": -2)")).scene); }).find("must be > 0"), std::string::npos);
}

TEST(OrthographicCamera, TheNDotVLineIsTheAnnulusOfTheParallelView) {
    // Under parallel rays N.V is the normal's z in view space at every point, so a sphere's N.V <= t
    // line is the ring between radius sqrt(1 - t^2) and 1: pi t^2 of the unit area, at any distance,
    // on both back ends. The perspective formula -fragPosition would tilt the view vector off the
    // axis towards the rim and draw a different ring.
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 192, 96), 320, 320);
    scene.image.alpha = true;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 3.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 2.5f;
    scene.keyLight().setSeedPosition(glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));  // head on: no unlit black
    validateScene(scene);
    const double t = double(scene.toon.silhouetteThreshold), pixelsPerUnit = 320.0 / 2.5;
    const double ring = 3.14159265 * t * t * pixelsPerUnit * pixelsPerUnit;
    auto silhouette = [](const Image& image) {
        std::size_t n = 0;
        for (const glm::vec4& c : image.color) n += c.a > 0.5f && c.r == 0.0f && c.g == 0.0f && c.b == 0.0f;
        return n;
    };
    const std::size_t near = silhouette(render(scene));
    EXPECT_NEAR(double(near), ring, 0.05 * ring);
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 1.5f);  // closer: a perspective eye would see a wider ring
    EXPECT_NEAR(double(silhouette(render(scene))), double(near), 0.01 * double(near));
    expectAgreement(compare(scene), "orthographic sphere");
}

TEST(OrthographicCamera, ATurntableFrameStaysOrthographic) {
    // A turntable turns the eye about the target; the view keeps its type and size (and so the
    // sphere its size on screen), and the turned frame's rays are parallel on both back ends.
    Scene scene = orthographicDefault(240, 135);
    scene.camera.turntable = 8;
    const Camera turned = turntableCamera(scene.camera, 3, 8);
    EXPECT_EQ(turned.type, CameraType::Orthographic);
    EXPECT_EQ(turned.size, scene.camera.size);
    EXPECT_TRUE(turned.parallel());
    EXPECT_NE(turned.eye, scene.camera.eye);
    scene.camera = turned;
    expectAgreement(compare(scene), "orthographic turntable frame 3");
}
