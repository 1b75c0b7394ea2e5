// The scene file's "lights" list: what each entry becomes (the key light is the seed's `light`, the
// others fill lights) and the strict reader's one-line errors.
#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>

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
