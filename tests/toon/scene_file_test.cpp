// The scene file format is a contract with users: every documented key, and errors that name the
// key and the file.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

const char* kIssueExample = R"({"image":  {"width": 1280, "height": 720, "background": [0, 0, 0]},
 "camera": {"eye": [0, 1, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fovy": 45, "near": 0.1, "far": 100},
 "light":  {"position": [3, 4, 5, 1], "color": [1, 1, 1], "ambientStrength": 0.1},
 "toon":   {"preset": "seed"},
 "shadows": false,
 "objects": [{"mesh": "meshes/bunny.ply",
              "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],
              "material": {"ambientColor": [0.1,0.05,0.05], "diffuseColor": [0.8,0.3,0.2],
                           "specularColor": [1,1,1], "emissionColor": [0,0,0],
                           "opacity": 1, "shininess": 2.5}}]})";

std::string errorOf(const std::string& json) {
    try {
        parseSceneDescription(json, "scene.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

std::string withObject(const std::string& objectJson) { return R"({"objects": [)" + objectJson + "]}"; }

}  // namespace

TEST(SceneFile, TheIssuesExampleParsesToTheseValues) {
    const SceneDescription d = parseSceneDescription(kIssueExample, "dir/scene.json");
    const Scene& s = d.scene;
    EXPECT_EQ(s.image.width, 1280);
    EXPECT_EQ(s.image.height, 720);
    EXPECT_EQ(s.camera.eye, glm::vec3(0, 1, 4));
    EXPECT_EQ(s.camera.fovy, 45.0f);
    EXPECT_EQ(s.camera.near, 0.1f);
    EXPECT_EQ(s.keyLight().seedPosition(), glm::vec4(3, 4, 5, 1));
    EXPECT_EQ(s.keyLight().ambientStrength, 0.1f);
    EXPECT_EQ(s.toon.name, "seed");
    EXPECT_FALSE(s.shadows);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].model, glm::mat4(1.0f));
    EXPECT_EQ(s.objects[0].material.diffuseColor, glm::vec3(0.8f, 0.3f, 0.2f));
    EXPECT_EQ(s.objects[0].material.shininess, 2.5f);
    EXPECT_EQ(d.meshPaths[0], "dir/meshes/bunny.ply");  // relative to the scene file
}

TEST(SceneFile, CameraIsExactlyLookAtAndPerspective) {
    const Scene s = parseSceneDescription(kIssueExample, "scene.json").scene;
    EXPECT_EQ(s.camera.view(), glm::lookAt(glm::vec3(0, 1, 4), glm::vec3(0), glm::vec3(0, 1, 0)));
    EXPECT_EQ(s.camera.projection(1280, 720), glm::perspective(glm::radians(45.0f), 1280.0f / 720.0f, 0.1f, 100.0f));
}

TEST(SceneFile, MatrixIsColumnMajorAndTransformsCompose) {
    // Column-major: the translation is in elements 12..14, as GLM and GLSL store it.
    const auto d = parseSceneDescription(withObject(R"({"mesh": "m.obj", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1]})"), "s.json");
    EXPECT_EQ(d.scene.objects[0].model * glm::vec4(0, 0, 0, 1), glm::vec4(5, 6, 7, 1));

    const auto trs = parseSceneDescription(
        withObject(R"({"mesh": "m.obj", "translate": [1, 2, 3], "rotate": [90, 0, 1, 0], "scale": 2})"), "s.json");
    glm::mat4 expected = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    expected = glm::rotate(expected, glm::radians(90.0f), glm::vec3(0, 1, 0));
    expected = glm::scale(expected, glm::vec3(2.0f));
    EXPECT_EQ(trs.scene.objects[0].model, expected);
}

TEST(SceneFile, ThreeNumberLightPositionIsAPoint) {
    const auto d = parseSceneDescription(R"({"light": {"position": [1, 2, 3]}, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(d.scene.keyLight().seedPosition(), glm::vec4(1, 2, 3, 1));
}

TEST(SceneFile, ToonOverridesAndPointLighting) {
    const auto d = parseSceneDescription(
        R"({"toon": {"preset": "seed", "lighting": "point", "silhouetteThreshold": 0.25}, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(d.scene.toon.lighting, LightingMode::Point);
    EXPECT_EQ(d.scene.toon.silhouetteThreshold, 0.25f);
    EXPECT_EQ(d.scene.toon.highlightThreshold, 0.97f);
}

TEST(SceneFile, UnknownKeysAreErrorsThatNameKeyAndFile) {
    EXPECT_EQ(errorOf(R"({"imagee": {}, "objects": [{"mesh": "m.obj"}]})").rfind("scene.json: imagee: unknown key", 0), 0u);
    EXPECT_NE(errorOf(R"({"camera": {"fov": 45}, "objects": [{"mesh": "m.obj"}]})").find("camera.fov: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(withObject(R"({"mesh": "m.obj", "material": {"diffuse": [1,1,1]}})")).find("objects[0].material.diffuse: unknown key"),
              std::string::npos);
}

TEST(SceneFile, WrongTypesAndShapesAreErrors) {
    EXPECT_NE(errorOf(R"({"image": {"width": "wide"}, "objects": [{"mesh": "m.obj"}]})").find("image.width: expected an integer, got a string"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"image": {"width": 12.5}, "objects": [{"mesh": "m.obj"}]})").find("image.width: expected an integer"), std::string::npos);
    EXPECT_NE(errorOf(R"({"camera": {"eye": [0, 1]}, "objects": [{"mesh": "m.obj"}]})").find("camera.eye: expected an array of 3 numbers"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"shadows": 1, "objects": [{"mesh": "m.obj"}]})").find("shadows: expected true or false"), std::string::npos);
    EXPECT_NE(errorOf(R"({"objects": []})").find("objects"), std::string::npos);
    EXPECT_NE(errorOf(R"({"objects": [{"matrix": [1]}]})").find("objects[0].mesh"), std::string::npos);
    EXPECT_NE(errorOf(R"({"toon": {"preset": "anime"}, "objects": [{"mesh": "m.obj"}]})").find("unknown toon preset"), std::string::npos);
    EXPECT_EQ(errorOf(R"([1, 2])"), "scene.json: expected a JSON object at the top level (a scene), got an array");
    EXPECT_EQ(errorOf(R"("scene")"), "scene.json: expected a JSON object at the top level (a scene), got a string");
}

TEST(SceneFile, ADuplicateKeyIsAnErrorWithItsPathAndBothLines) {
    // JSON parsers keep the last of two equal keys; a scene file that says a thing twice is a mistake.
    EXPECT_EQ(errorOf("{\"image\": {\"samples\": 2,\n  \"width\": 8,\n  \"samples\": 4},\n \"objects\": [{\"mesh\": \"m.obj\"}]}"),
              "scene.json: image.samples: duplicate key, on lines 1 and 3 (JSON would keep only the last; give each key once)");
    EXPECT_EQ(errorOf(withObject("{\"mesh\": \"a.obj\"}, {\"mesh\": \"b.obj\",\n \"material\": {\"opacity\": 1, \"opacity\": 0.5}}")),
              "scene.json: objects[1].material.opacity: duplicate key, twice on line 2 (JSON would keep only the last; give each key once)");
    EXPECT_EQ(errorOf("{\"objects\": [{\"mesh\": \"m.obj\"}],\n\n\"objects\": []}"),
              "scene.json: objects: duplicate key, on lines 1 and 3 (JSON would keep only the last; give each key once)");
    // Equal keys in different objects, and a key's text inside a string value, are no duplicates.
    EXPECT_EQ(errorOf(withObject(R"({"mesh": "\"mesh\": x.obj"}, {"mesh": "b.obj", "material": {"opacity": 1}})")), "");
    // Escapes are compared decoded: "\u006desh" is "mesh".
    EXPECT_NE(errorOf(withObject(R"({"mesh": "a.obj", "\u006desh": "b.obj"})")).find("objects[0].mesh: duplicate key"), std::string::npos);
}

TEST(SceneFile, KeysTheShadingNeverReadsAreListed) {
    const SceneDescription d = parseSceneDescription(
        R"({"light": {"position": [1, 2, 3], "color": [1, 1, 1], "ambientStrength": 0.2},
            "objects": [{"mesh": "a.obj", "material": {"diffuseColor": [1, 0, 0], "shininess": 2}},
                        {"mesh": "b.obj", "material": {"specularColor": [1, 1, 1], "emissionColor": [0, 0, 0], "opacity": 1}}]})",
        "scene.json");
    EXPECT_EQ(d.ignoredKeys, (std::vector<std::string>{"light.color", "light.ambientStrength", "objects[1].material.specularColor",
                                                       "objects[1].material.emissionColor"}));
    EXPECT_TRUE(parseSceneDescription(withObject(R"({"mesh": "a.obj"})"), "scene.json").ignoredKeys.empty());
    // The opacity is read (both back ends blend it), within [0, 1].
    EXPECT_NE(errorOf(withObject(R"({"mesh": "a.obj", "material": {"opacity": 1.5}})")).find("objects[0].material.opacity"), std::string::npos);
    EXPECT_NE(errorOf(withObject(R"({"mesh": "a.obj", "material": {"opacity": -0.1}})")).find("objects[0].material.opacity"), std::string::npos);
}

TEST(SceneFile, MalformedJsonGivesLineAndColumn) {
    const std::string e = errorOf("{\n  \"image\": {\"width\": 10,,\n}");
    EXPECT_EQ(e.rfind("scene.json: malformed JSON", 0), 0u) << e;
    EXPECT_NE(e.find("line 2"), std::string::npos) << e;
    EXPECT_NE(e.find("column"), std::string::npos) << e;
}

TEST(SceneFile, MeshesAreSharedAndLoadedRelativeToTheSceneFile) {
    TempDir dir;
    std::filesystem::create_directory(dir.file("meshes"));
    writePly(dir.file("meshes/s.ply"), makeSphere(glm::vec3(0), 1.0f, 8, 4));
    writeText(dir.file("scene.json"), R"({"objects": [{"mesh": "meshes/s.ply"}, {"mesh": "meshes/s.ply", "translate": [3, 0, 0]}]})");
    const LoadedScene loaded = loadSceneFile(dir.file("scene.json"));
    ASSERT_EQ(loaded.scene.objects.size(), 2u);
    EXPECT_EQ(loaded.scene.objects[0].mesh, loaded.scene.objects[1].mesh);  // read once
    EXPECT_EQ(loaded.triangles, 2 * loaded.scene.objects[0].mesh->triangleCount());
}

TEST(SceneFile, BareMeshIsFramedByItsProjectedBounds) {
    TempDir dir;
    writePly(dir.file("s.ply"), makeSphere(glm::vec3(10, 0, 0), 2.0f, 48, 24));
    SceneLoadOptions options;
    options.width = 300;
    options.height = 200;
    const LoadedScene loaded = loadSceneFile(dir.file("s.ply"), options);
    const Scene& s = loaded.scene;
    EXPECT_EQ(s.image.width, 300);
    EXPECT_EQ(s.image.background, kBareMeshBackground);
    EXPECT_EQ(s.camera.fovy, 45.0f);
    // A sphere is centred, seen from the three-quarter direction of the file's axes (its variances
    // are equal, so the file's axes are its principal axes).
    EXPECT_NEAR(glm::distance(s.camera.target, glm::vec3(10, 0, 0)), 0.0f, 0.02f);
    const glm::vec3 direction = glm::normalize(s.camera.eye - s.camera.target);
    EXPECT_NEAR(direction.y, std::sin(glm::radians(25.0f)), 1e-3f);
    EXPECT_GT(direction.x, 0.0f);
    EXPECT_GT(direction.z, direction.x);
    // Its outline, every vertex projected, spans 85 % of the vertical field (the narrower at 3:2).
    const glm::mat4 clip = s.camera.projection(300, 200) * s.camera.view();
    float top = -1.0f, bottom = 1.0f;
    for (const glm::vec3& p : s.objects[0].mesh->positions) {
        const glm::vec4 c = clip * glm::vec4(p, 1.0f);
        top = std::max(top, c.y / c.w), bottom = std::min(bottom, c.y / c.w);
    }
    EXPECT_NEAR(top, 0.85f, 0.01f);
    EXPECT_NEAR(bottom, -0.85f, 0.01f);
    const float distance = glm::distance(s.camera.eye, s.camera.target);
    EXPECT_LT(s.camera.near, distance - 2.0f);
    EXPECT_GT(s.camera.far, distance + 2.0f);
    // The light is behind the eye, upper right, in view space.
    const glm::vec3 light = glm::normalize(glm::vec3(s.camera.view() * s.keyLight().seedPosition()));
    EXPECT_GT(light.x, 0.0f);
    EXPECT_GT(light.y, 0.0f);
    EXPECT_GT(light.z, 0.0f);
}

TEST(SceneFile, FileTypeThatIsNeitherSceneNorMeshIsRefused) {
    TempDir dir;
    writeText(dir.file("scene.yaml"), "objects: []\n");
    try {
        loadSceneFile(dir.file("scene.yaml"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unknown file type"), std::string::npos) << e.what();
    }
}

TEST(SceneFile, EveryBundledSceneLoads) {
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() + "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        const LoadedScene loaded = loadSceneFile(entry.path().string());
        EXPECT_GT(loaded.triangles, 0u);
    }
}
