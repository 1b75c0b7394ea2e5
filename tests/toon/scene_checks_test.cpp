// The checks a mesh and a scene pass before anything is traced (issue 15, items 5 and 6): they are
// relative to the geometry's own size, so the same shape at 1e-7 and at 1e10 passes the checks it
// passes at 1, and they refuse a model matrix the two back ends would draw differently.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

MeshArrays tetrahedron(float size) {
    MeshArrays arrays;
    arrays.positions = {glm::vec3(0.0f), glm::vec3(size, 0.0f, 0.0f), glm::vec3(0.0f, size, 0.0f), glm::vec3(0.0f, 0.0f, size)};
    arrays.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    return arrays;
}

std::string refusal(const Scene& scene) {
    try {
        validateScene(scene);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ScaleAwareChecks, ATetrahedronKeepsEveryTriangleAtEveryScale) {
    for (const float size : {1e-9f, 1e-7f, 1.0f, 1e10f, 5e10f}) {
        SCOPED_TRACE(size);
        const LoadedMesh loaded = meshFromArrays(tetrahedron(size), "tetrahedron");
        EXPECT_EQ(loaded.mesh->triangleCount(), 4u);
        EXPECT_EQ(loaded.mesh->stats.droppedDegenerate, 0u);
        // The vertex normals are those of the unit tetrahedron: at the corner on the origin the
        // three axis-aligned faces' normals average to the diagonal (these faces wind so that
        // faceNormal gives +x, +y, +z).
        const glm::vec3 corner = loaded.mesh->normals[0];
        EXPECT_NEAR(corner.x, 1.0 / std::sqrt(3.0), 1e-5);
        EXPECT_NEAR(corner.y, 1.0 / std::sqrt(3.0), 1e-5);
        EXPECT_NEAR(corner.z, 1.0 / std::sqrt(3.0), 1e-5);
    }
}

TEST(ScaleAwareChecks, ARealZeroAreaTriangleIsStillDropped) {
    MeshArrays arrays = tetrahedron(1e10f);
    arrays.positions.push_back(glm::vec3(2e10f, 0.0f, 0.0f));
    arrays.triangles.push_back({0, 1, 4});  // three points on the x axis
    const LoadedMesh loaded = meshFromArrays(std::move(arrays), "tetrahedron");
    EXPECT_EQ(loaded.mesh->triangleCount(), 4u);
    EXPECT_EQ(loaded.mesh->stats.droppedDegenerate, 1u);
}

TEST(ScaleAwareChecks, FramingATinyMeshPlacesALightTheChecksAccept) {
    // The framing puts the light beside the eye, as far from it as the model is big: for a mesh
    // 1e-7 across that is 1e-7, which a test against 1e-6 (absolute) once called "at the eye".
    for (const float size : {1e-7f, 1e-4f, 1.0f, 1e10f}) {
        SCOPED_TRACE(size);
        const LoadedMesh loaded = meshFromArrays(tetrahedron(size), "tetrahedron");
        Scene scene = sceneWithMesh(*loaded.mesh, 16, 16);
        frameScene(scene);
        placeLightBehindEye(scene);
        EXPECT_EQ(refusal(scene), "");
    }
}

TEST(ScaleAwareChecks, ALightAtTheEyeIsRefusedAndADirectionNeverIs) {
    Scene scene = sceneWithMesh(*meshFromArrays(tetrahedron(1e-7f), "tetrahedron").mesh, 16, 16);
    scene.camera.eye = glm::vec3(3e-7f, 2e-7f, 4e-7f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.near = 1e-8f;
    scene.camera.far = 1e-5f;
    scene.keyLight().setSeedPosition(glm::vec4(scene.camera.eye, 1.0f));
    EXPECT_NE(refusal(scene).find("lights[0].position: is at the camera eye"), std::string::npos) << refusal(scene);
    scene.keyLight().setSeedPosition(glm::vec4(scene.camera.eye + glm::vec3(1e-8f, 0.0f, 0.0f), 1.0f));  // 2% of the eye's distance
    EXPECT_EQ(refusal(scene), "");
    // A direction has no position: an eye a billion units out says nothing about it.
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 1e9f);
    scene.camera.far = 2e9f;
    scene.keyLight().setSeedPosition(glm::vec4(0.3f, 1.0f, 0.2f, 0.0f));
    EXPECT_EQ(refusal(scene), "");
    scene.keyLight().setSeedPosition(glm::vec4(0.0f));
    EXPECT_NE(refusal(scene).find("lights[0].direction: must not be the zero vector"), std::string::npos);
}

TEST(ModelMatrix, ANonAffineModelMatrixBuiltInCodeIsRefusedNamingTheObject) {
    Scene scene = sceneWithMesh(*meshFromArrays(tetrahedron(1.0f), "tetrahedron").mesh, 16, 16);
    scene.objects.push_back(scene.objects[0]);
    EXPECT_EQ(refusal(scene), "");
    glm::mat4 ones(1.0f);
    ones[0][3] = ones[1][3] = ones[2][3] = 1.0f;  // the bottom row (1, 1, 1, 1)
    glm::mat4 negative(1.0f);
    negative[3][3] = -1.0f;  // w = -1: the raster divides it away, the tracer ignored it
    for (const glm::mat4& model : {ones, negative}) {
        scene.objects[1].model = model;
        const std::string message = refusal(scene);
        EXPECT_NE(message.find("objects[1]: the model matrix is not affine"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos);
    }
}

TEST(ModelMatrix, ANonFiniteTranslationOrAxisBuiltInCodeIsRefusedNamingTheObject) {
    Scene scene = sceneWithMesh(*meshFromArrays(tetrahedron(1.0f), "tetrahedron").mesh, 16, 16);
    scene.objects.push_back(scene.objects[0]);
    for (const float bad : {NAN, INFINITY}) {
        for (const int column : {0, 3}) {  // an axis, the translation
            glm::mat4 model(1.0f);
            model[column][1] = bad;
            scene.objects[1].model = model;
            const std::string message = refusal(scene);
            EXPECT_NE(message.find("objects[1]: the model matrix holds"), std::string::npos) << message;
            EXPECT_NE(message.find("column " + std::to_string(column) + ", row 1"), std::string::npos) << message;
        }
    }
}

TEST(ModelMatrix, SingularIsRelativeToTheMatrixSize) {
    TempDir dir;
    const std::string mesh = sourceDir() + "/scenes/meshes/sphere.ply";
    auto load = [&](const std::string& object) {
        writeText(dir.file("s.json"), R"({"objects": [{"mesh": ")" + mesh + "\", " + object + "}]}");
        return loadSceneFile(dir.file("s.json"));
    };
    // A uniform scale of 1e-5 (determinant 1e-15) is as invertible as a scale of 1.
    EXPECT_NO_THROW(load(R"("scale": 1e-5)"));
    try {
        load(R"("matrix": [1,0,0,0, 1,1e-12,0,0, 0,0,1,0, 0,0,0,1])");  // two columns parallel to 1e-12
        FAIL() << "expected a refusal";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("the model matrix is singular"), std::string::npos) << e.what();
    }
}
