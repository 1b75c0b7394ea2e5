// The scene file's "lights" list: what each entry becomes (the key light is the seed's `light`, the
// others fill lights) and the strict reader's one-line errors.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;

namespace {

const char* kObjects = R"("objects": [{"mesh": "m.ply"}])";

Scene parse(const std::string& lights) {
    return parseSceneDescription("{\"lights\": " + lights + ", " + kObjects + "}", "scene.json").scene;
}

std::string errorOf(const std::string& lights) {
    try {
        parse(lights);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

void expectError(const std::string& lights, const std::string& part) {
    const std::string message = errorOf(lights);
    EXPECT_NE(message.find("scene.json"), std::string::npos) << message;
    EXPECT_NE(message.find(part), std::string::npos) << "expected \"" << part << "\" in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

}  // namespace

TEST(SceneLights, TheFirstLightIsTheKeyAndTheOthersAreFillLights) {
    const Scene s = parse(R"([{"type": "point", "position": [1, 2, 3], "color": [1, 0.5, 0.25], "ambientStrength": 0.2},
                              {"type": "directional", "direction": [0, -2, 0], "intensity": 0.5, "shadows": true},
                              {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "innerAngle": 10, "outerAngle": 20}])");
    EXPECT_EQ(s.light.position, glm::vec4(1, 2, 3, 1));
    EXPECT_EQ(s.light.color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(s.light.ambientStrength, 0.2f);
    EXPECT_FALSE(s.light.shadows.has_value());
    ASSERT_EQ(s.fillLights.size(), 2u);
    EXPECT_EQ(s.fillLights[0].type, LightType::Directional);
    EXPECT_FLOAT_EQ(s.fillLights[0].intensity, 0.5f);
    EXPECT_TRUE(s.fillLights[0].castsShadows(false));
    EXPECT_EQ(s.fillLights[1].type, LightType::Spot);
    EXPECT_FLOAT_EQ(s.fillLights[1].outerAngle, 20.0f);
    EXPECT_FALSE(s.fillLights[1].castsShadows(false));
    EXPECT_TRUE(s.fillLights[1].castsShadows(true));
}

TEST(SceneLights, KeyTrueChoosesTheKeyAndADirectionalKeyPointsTowardsTheLight) {
    const Scene s = parse(R"([{"type": "point", "position": [1, 2, 3]},
                              {"type": "directional", "direction": [0, -2, 0], "key": true, "shadows": false}])");
    EXPECT_EQ(s.light.position, glm::vec4(0, 1, 0, 0));
    EXPECT_EQ(s.light.shadows, std::optional<bool>(false));
    ASSERT_EQ(s.fillLights.size(), 1u);
    EXPECT_EQ(s.fillLights[0].position, glm::vec3(1, 2, 3));
}

TEST(SceneLights, OneLightInTheListIsTheSeedsLight) {
    const Scene s = parse(R"([{"type": "point", "position": [3, 4, 5]}])");
    EXPECT_EQ(s.light.position, Light{}.position);
    EXPECT_TRUE(s.fillLights.empty());
}

TEST(SceneLights, TheKeyLightMayBeASpotOfAnyIntensity) {
    const Scene s = parse(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, -2, 0], "intensity": 2.5,
                               "innerAngle": 12, "outerAngle": 24, "shadows": true},
                              {"type": "point", "position": [1, 2, 3], "intensity": 0.5}])");
    EXPECT_EQ(s.light.position, glm::vec4(0, 4, 0, 1));
    EXPECT_FLOAT_EQ(s.light.intensity, 2.5f);
    ASSERT_TRUE(s.light.spot.has_value());
    EXPECT_EQ(s.light.spot->direction, glm::vec3(0, -2, 0));
    EXPECT_FLOAT_EQ(s.light.spot->innerAngle, 12.0f);
    EXPECT_FLOAT_EQ(s.light.spot->outerAngle, 24.0f);
    EXPECT_EQ(s.light.shadows, std::optional<bool>(true));
    ASSERT_EQ(s.fillLights.size(), 1u);
    EXPECT_FLOAT_EQ(s.fillLights[0].intensity, 0.5f);
    // A point or directional key of another intensity has no cone.
    const Scene dim = parse(R"([{"type": "directional", "direction": [0, -1, 0], "intensity": 0.25}])");
    EXPECT_EQ(dim.light.position, glm::vec4(0, 1, 0, 0));
    EXPECT_FLOAT_EQ(dim.light.intensity, 0.25f);
    EXPECT_FALSE(dim.light.spot.has_value());
    // Without intensity or cone the key is the seed's light exactly.
    const Scene seed = parse(R"([{"type": "point", "position": [3, 4, 5]}])");
    EXPECT_EQ(seed.light.intensity, 1.0f);
    EXPECT_FALSE(seed.light.spot.has_value());
}

TEST(SceneLights, BadKeyLightValuesAreOneLineErrors) {
    expectError(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "intensity": -0.5}])",
                "lights[0].intensity: must not be negative");
    expectError(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "innerAngle": 30, "outerAngle": 30}])",
                "lights[0].outerAngle: need 0 <= innerAngle < outerAngle <= 90");
    expectError(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "outerAngle": 100}])",
                "lights[0].outerAngle: need 0 <= innerAngle < outerAngle <= 90");
    expectError(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, 0, 0]}])", "lights[0].direction: must not be the zero vector");
    // A scene built in code gets the same limits from validateScene.
    const Scene scene = celray::testing::sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 16, 8), 32, 32);
    const auto invalid = [&](const Light& light) {
        Scene s = scene;
        s.light = light;
        try {
            validateScene(s);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    Light light = scene.light;
    light.intensity = -1.0f;
    EXPECT_NE(invalid(light).find("light: intensity must be finite and not negative"), std::string::npos) << invalid(light);
    light.intensity = 2.0f;
    light.spot = LightCone{glm::vec3(0, -1, 0), 40.0f, 20.0f};
    EXPECT_NE(invalid(light).find("light: the spot needs 0 <= innerAngle < outerAngle <= 90"), std::string::npos) << invalid(light);
    light.spot = LightCone{glm::vec3(0.0f), 10.0f, 20.0f};
    EXPECT_NE(invalid(light).find("not the zero vector"), std::string::npos) << invalid(light);
    light.spot = LightCone{glm::vec3(0, -1, 0), 10.0f, 20.0f};
    light.position.w = 0.0f;
    EXPECT_NE(invalid(light).find("a spot light needs a position"), std::string::npos) << invalid(light);
    light.position.w = 1.0f;
    EXPECT_EQ(invalid(light), "");
}

TEST(SceneLights, StrictErrors) {
    EXPECT_NE(errorOf("[]").find("non-empty array"), std::string::npos);
    expectError(R"([{"type": "area", "position": [0, 1, 0]}])", "lights[0].type: expected \"point\", \"directional\" or \"spot\"");
    expectError(R"([{"position": [0, 1, 0]}])", "lights[0].type: missing");
    expectError(R"([{"type": "point"}])", "lights[0].position: missing");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "direction": [0, 1, 0]}])", "lights[0].direction");
    expectError(R"([{"type": "directional", "position": [0, 1, 0], "direction": [0, 1, 0]}])", "lights[0].position");
    expectError(R"([{"type": "directional", "direction": [0, 0, 0]}])", "must not be the zero vector");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "colour": [1, 1, 1]}])", "lights[0].colour: unknown key");
    expectError(R"([{"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 1, 0], "innerAngle": 5}])",
                "lights[1].innerAngle: only a spot light has a cone");
    expectError(R"([{"type": "point", "position": [0, 1, 0]}, {"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                    "innerAngle": 30, "outerAngle": 20}])",
                "need 0 <= innerAngle < outerAngle <= 90");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "key": true}, {"type": "point", "position": [0, 2, 0], "key": true}])",
                "lights[1].key: two key lights");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "key": false}])", "one light must drive the bands");
    expectError(R"([{"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 2, 0], "ambientStrength": 0.3}])",
                "lights[1].ambientStrength: applies to the key light only");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "intensity": -1}])", "lights[0].intensity: must not be negative");
    expectError(R"([{"type": "point", "position": [0, 1, 0], "shadows": 1}])", "lights[0].shadows: expected true or false");
    std::string nine = "[";
    for (int i = 0; i < 9; ++i) nine += std::string(i ? ", " : "") + R"({"type": "point", "position": [0, 1, 0]})";
    expectError(nine + "]", "9 lights; celray draws at most 8");
    const std::string both = R"({"light": {"position": [1, 1, 1]}, "lights": [{"type": "point", "position": [0, 1, 0]}], )" +
                             std::string(kObjects) + "}";
    try {
        parseSceneDescription(both, "scene.json");
        ADD_FAILURE() << "light and lights together must be refused";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
    }
}
