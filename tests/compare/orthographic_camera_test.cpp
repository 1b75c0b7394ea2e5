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
    EXPECT_NE(errorOf([&] { loadSceneFile(scene(R"("type": "orthographic", "size": 0)")); }).find("size (an orthographic camera's view height) must be > 0"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { loadSceneFile(scene(R"("type": "orthographic", "size": -2)")); }).find("must be > 0"), std::string::npos);
}
