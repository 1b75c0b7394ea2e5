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
    EXPECT_EQ(s.keyLight().seedPosition(), glm::vec4(1, 2, 3, 1));
    EXPECT_EQ(s.keyLight().color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(s.keyLight().ambientStrength, 0.2f);
    EXPECT_FALSE(s.keyLight().shadows.has_value());
    ASSERT_EQ(s.fillLightCount(), 2u);
    EXPECT_EQ(s.lights[1].type, LightType::Directional);
    EXPECT_FLOAT_EQ(s.lights[1].intensity, 0.5f);
    EXPECT_TRUE(s.lights[1].castsShadows(false));
    EXPECT_EQ(s.lights[2].type, LightType::Spot);
    EXPECT_FLOAT_EQ(s.lights[2].outerAngle, 20.0f);
    EXPECT_FALSE(s.lights[2].castsShadows(false));
    EXPECT_TRUE(s.lights[2].castsShadows(true));
}

TEST(SceneLights, KeyTrueChoosesTheKeyAndADirectionalKeyPointsTowardsTheLight) {
    const Scene s = parse(R"([{"type": "point", "position": [1, 2, 3]},
                              {"type": "directional", "direction": [0, -2, 0], "key": true, "shadows": false}])");
    EXPECT_EQ(s.keyLight().seedPosition(), glm::vec4(0, 1, 0, 0));
    EXPECT_EQ(s.keyLight().shadows, std::optional<bool>(false));
    ASSERT_EQ(s.fillLightCount(), 1u);
    EXPECT_EQ(s.lights[1].position, glm::vec3(1, 2, 3));
}

TEST(SceneLights, OneLightInTheListIsTheSeedsLight) {
    const Scene s = parse(R"([{"type": "point", "position": [3, 4, 5]}])");
    EXPECT_EQ(s.keyLight().seedPosition(), Light{}.seedPosition());
    EXPECT_EQ(s.fillLightCount(), 0u);
}

TEST(SceneLights, TheKeyLightMayBeASpotOfAnyIntensity) {
    const Scene s = parse(R"([{"type": "spot", "position": [0, 4, 0], "direction": [0, -2, 0], "intensity": 2.5,
                               "innerAngle": 12, "outerAngle": 24, "shadows": true},
                              {"type": "point", "position": [1, 2, 3], "intensity": 0.5}])");
    EXPECT_EQ(s.keyLight().seedPosition(), glm::vec4(0, 4, 0, 1));
    EXPECT_FLOAT_EQ(s.keyLight().intensity, 2.5f);
    ASSERT_EQ(s.keyLight().type, LightType::Spot);
    EXPECT_EQ(s.keyLight().direction, glm::vec3(0, -2, 0));
    EXPECT_FLOAT_EQ(s.keyLight().innerAngle, 12.0f);
    EXPECT_FLOAT_EQ(s.keyLight().outerAngle, 24.0f);
    EXPECT_EQ(s.keyLight().shadows, std::optional<bool>(true));
    ASSERT_EQ(s.fillLightCount(), 1u);
    EXPECT_FLOAT_EQ(s.lights[1].intensity, 0.5f);
    // A point or directional key of another intensity has no cone.
    const Scene dim = parse(R"([{"type": "directional", "direction": [0, -1, 0], "intensity": 0.25}])");
    EXPECT_EQ(dim.keyLight().seedPosition(), glm::vec4(0, 1, 0, 0));
    EXPECT_FLOAT_EQ(dim.keyLight().intensity, 0.25f);
    EXPECT_EQ(dim.keyLight().type, LightType::Directional);
    // Without intensity or cone the key is the seed's light exactly.
    const Scene seed = parse(R"([{"type": "point", "position": [3, 4, 5]}])");
    EXPECT_EQ(seed.keyLight().intensity, 1.0f);
    EXPECT_EQ(seed.keyLight().type, LightType::Point);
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
        s.keyLight() = light;
        try {
            validateScene(s);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    Light light = scene.keyLight();
    light.intensity = -1.0f;
    EXPECT_NE(invalid(light).find("lights[0].intensity: must not be negative"), std::string::npos) << invalid(light);
    light.intensity = 2.0f;
    light.type = LightType::Spot;
    light.direction = glm::vec3(0, -1, 0);
    light.innerAngle = 40.0f;
    light.outerAngle = 20.0f;
    EXPECT_NE(invalid(light).find("lights[0].outerAngle: need 0 <= innerAngle < outerAngle <= 90"), std::string::npos) << invalid(light);
    light.type = LightType::Spot;
    light.direction = glm::vec3(0.0f);
    light.innerAngle = 10.0f;
    light.outerAngle = 20.0f;
    EXPECT_NE(invalid(light).find("lights[0].direction: must not be the zero vector"), std::string::npos) << invalid(light);
    light.type = LightType::Spot;
    light.direction = glm::vec3(0, -1, 0);
    light.innerAngle = 10.0f;
    light.outerAngle = 20.0f;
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

// The seed's one "light" block becomes the key light of Scene::lights; its w convention is only a
// conversion, exact both ways (a direction towards the light is -direction).
TEST(SceneLights, TheSeedsLightBlockBecomesTheKeyLight) {
    const auto seed = [](const std::string& light) {
        return parseSceneDescription("{\"light\": " + light + ", " + kObjects + "}", "scene.json").scene;
    };
    const Scene point = seed(R"({"position": [1, 2, 3], "color": [1, 0.5, 0.25], "ambientStrength": 0.3})");
    ASSERT_EQ(point.lights.size(), 1u);
    EXPECT_EQ(point.keyLight().type, LightType::Point);
    EXPECT_EQ(point.keyLight().position, glm::vec3(1, 2, 3));
    EXPECT_EQ(point.keyLight().color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(point.keyLight().ambientStrength, 0.3f);
    const Scene towards = seed(R"({"position": [0.3, 1, 0.2, 0]})");
    EXPECT_EQ(towards.keyLight().type, LightType::Directional);
    EXPECT_EQ(towards.keyLight().direction, glm::vec3(-0.3f, -1.0f, -0.2f));
    EXPECT_EQ(towards.keyLight().seedPosition(), glm::vec4(0.3f, 1.0f, 0.2f, 0.0f));
    std::string message;
    try {
        seed(R"({"position": [1, 2, 3, 0.5]})");
    } catch (const Error& e) {
        message = e.what();
    }
    EXPECT_EQ(message, "scene.json: light.position: w must be 1 (a point) or 0 (a direction)");
    // Setting the uniform back keeps the light's other values; a spot stays a spot.
    Light spot;
    spot.type = LightType::Spot;
    spot.intensity = 2.0f;
    spot.setSeedPosition(glm::vec4(4, 5, 6, 1));
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_EQ(spot.position, glm::vec3(4, 5, 6));
    EXPECT_EQ(spot.intensity, 2.0f);
}

// The file's entry index names a bad value, whichever entry the list makes the key (lights[0] of
// Scene::lights).
TEST(SceneLights, ABadValueIsNamedByItsIndexInTheFile) {
    expectError(R"([{"type": "point", "position": [0, 1, 0]}, {"type": "point", "position": [0, 2, 0], "key": true, "intensity": -2}])",
                "lights[1].intensity: must not be negative");
    const Scene s = parse(R"([{"type": "point", "position": [0, 1, 0]}, {"type": "directional", "direction": [0, -3, 0], "key": true}])");
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.keyLight().type, LightType::Directional);
    EXPECT_EQ(s.keyLight().direction, glm::vec3(0, -1, 0));  // the seed's lightPosition of a directional key is a unit vector
    EXPECT_EQ(s.lights[1].position, glm::vec3(0, 1, 0));
}
