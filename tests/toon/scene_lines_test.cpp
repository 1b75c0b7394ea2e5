// The scene file's "lines" blocks: the issue's example, per-object overrides, and errors that name
// the key and the file.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;

TEST(SceneLines, TheIssuesExampleParsesToTheseValues) {
    const Scene s = parseSceneDescription(R"({"lines": {"width": 2.0, "color": [0, 0, 0], "kinds": ["outline", "crease", "depth", "material"],
        "creaseAngle": 30, "depthThreshold": 0.05, "quality": 1}, "objects": [{"mesh": "m.obj"}]})", "s.json").scene;
    EXPECT_TRUE(s.lines.enabled);
    EXPECT_EQ(s.lines.width, 2.0f);
    EXPECT_EQ(s.lines.kinds, kLineDefaultKinds);
    EXPECT_EQ(s.lines.creaseAngle, 30.0f);
    EXPECT_EQ(s.lines.depthThreshold, 0.05f);
    EXPECT_EQ(s.lines.quality, 1);
    EXPECT_FALSE(s.objects[0].lines.has_value()) << "an object without a block follows the scene's style";
}

TEST(SceneLines, NoBlockDrawsNothingAndTheSilhouetteLineStaysOn) {
    const Scene s = parseSceneDescription(R"({"objects": [{"mesh": "m.obj"}]})", "s.json").scene;
    EXPECT_FALSE(s.lines.enabled);
    EXPECT_TRUE(s.toon.silhouetteLine);
    const Scene off = parseSceneDescription(R"({"toon": {"silhouetteLine": false}, "objects": [{"mesh": "m.obj"}]})", "s.json").scene;
    EXPECT_FALSE(off.toon.silhouetteLine);
    EXPECT_EQ(silhouetteCutoff(off.toon), -1.0f);
}

TEST(SceneLines, AnObjectOverridesKeyByKeyOrTurnsItsLinesOff) {
    const Scene s = parseSceneDescription(R"({"lines": {"width": 3, "color": [0.1, 0.2, 0.3], "kinds": ["outline"]},
        "objects": [{"mesh": "a.obj", "lines": {"width": 1.5, "priority": 2}}, {"mesh": "b.obj", "lines": false},
                    {"mesh": "c.obj", "lines": true}, {"mesh": "d.obj"}]})", "s.json").scene;
    ASSERT_TRUE(s.objects[0].lines.has_value());
    EXPECT_EQ(s.objects[0].lines->width, 1.5f);
    EXPECT_EQ(s.objects[0].lines->priority, 2);
    EXPECT_EQ(s.objects[0].lines->color, glm::vec3(0.1f, 0.2f, 0.3f)) << "keys the object does not give come from the scene";
    EXPECT_EQ(s.objects[0].lines->kinds, kLineOutline);
    ASSERT_TRUE(s.objects[1].lines.has_value());
    EXPECT_FALSE(s.objects[1].lines->enabled);
    EXPECT_TRUE(s.objects[2].lines->enabled);
    EXPECT_EQ(s.objects[2].lines->width, 3.0f);
    EXPECT_FALSE(s.objects[3].lines.has_value());
}

TEST(SceneLines, BadValuesAreErrorsNamingTheKey) {
    const std::string object = R"(, "objects": [{"mesh": "m.obj"}]})";
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"widht": 2})" + object).find("scene.json: lines.widht: unknown key"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"width": 0})" + object).find("lines.width: must be between 0.25 and 64"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"width": 100})" + object).find("lines.width"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"kinds": ["outline", "hatching"]})" + object).find("lines.kinds: unknown line kind \"hatching\""),
              std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"kinds": ["crease", "crease"]})" + object).find("listed twice"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"kinds": "outline"})" + object).find("lines.kinds: expected an array"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"quality": 5})" + object).find("lines.quality: must be between 1 and 4"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"creaseAngle": 200})" + object).find("lines.creaseAngle"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"depthThreshold": -1})" + object).find("lines.depthThreshold"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": {"color": [2, 0, 0]})" + object).find("lines.color"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"lines": 2)" + object).find("scene.json: lines: expected true, false or an object of line settings, got an integer"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "m.obj", "lines": {"with": 2}}]})").find("objects[0].lines.with: unknown key"), std::string::npos);
    EXPECT_NE(celray::testing::sceneDescriptionError(R"({"toon": {"silhouetteLine": 0}, "objects": [{"mesh": "m.obj"}]})").find("toon.silhouetteLine: expected true or false"),
              std::string::npos);
}

TEST(SceneLines, ValidationHoldsScenesBuiltInCodeToTheSameLimits) {
    Scene scene = parseSceneDescription(R"({"objects": [{"mesh": "m.obj"}]})", "s.json").scene;
    scene.lines.quality = 0;
    try {
        validateLineStyle(scene.lines, "code", "lines");
        FAIL() << "quality 0 accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("code: lines.quality: must be between 1 and 4"), std::string::npos);
    }
}
