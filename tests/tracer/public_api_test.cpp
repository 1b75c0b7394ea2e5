// Using celray as a back end from C++: explicit matrices from a raster program give the same image
// as the scene file's lookAt/perspective description.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/procedural_meshes.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

TEST(PublicApi, ExplicitMatricesRenderTheSameImageAsLookAt) {
    Scene described = sceneWithMesh(makeTorus(glm::vec3(0), 1.0f, 0.4f, 48, 24), 160, 120);
    described.camera.eye = glm::vec3(1, 2, 4);
    described.camera.target = glm::vec3(0, 0, 0);
    described.camera.fovy = 50.0f;
    Scene explicitScene = described;
    explicitScene.camera = Camera::fromMatrices(described.camera.view(), described.camera.projection(160, 120));
    validateScene(explicitScene);
    const Framebuffer a = renderScene(described, true);
    const Framebuffer b = renderScene(explicitScene, true);
    ASSERT_EQ(a.color.size(), b.color.size());
    int covered = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        EXPECT_EQ(a.color[i], b.color[i]) << "pixel " << i;
        covered += a.records[i].object != kNoHit;
    }
    EXPECT_GT(covered, 1000);
    EXPECT_NEAR(glm::distance(explicitScene.camera.eye, described.camera.eye), 0.0f, 1e-5f);
}

TEST(PublicApi, SingularExplicitMatricesAreRefused) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0), 1.0f, 8, 4), 10, 10);
    scene.camera = Camera::fromMatrices(glm::mat4(0.0f), glm::mat4(1.0f));
    EXPECT_THROW(validateScene(scene), std::exception);
}
