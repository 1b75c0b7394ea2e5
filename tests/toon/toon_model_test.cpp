// The general toon model's formulas (toon_model.cpp) point by point, its scene keys (strict, with
// one-line errors) and its ramp file (read through the image module).
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/toon_ramp.hpp>
#include "toon/shading/toon_shading.hpp"
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_model.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

const glm::vec3 kLow(0.1f, 0.2f, 0.3f), kMid(0.4f, 0.5f, 0.6f), kTop(0.9f, 0.8f, 0.7f);

ToonModelBand colorBand(float above, const glm::vec3& color) {
    ToonModelBand b;
    b.above = above;
    b.hasColor = true;
    b.color = color;
    return b;
}

ToonModel threeBands(float softness = 0.0f) {
    ToonModel m;
    m.bands = {colorBand(0.0f, kLow), colorBand(0.4f, kMid), colorBand(0.8f, kTop)};
    m.softness = softness;
    return m;
}

ToonModelInput at(float intensity, float facing = 1.0f) {
    ToonModelInput in;
    in.intensity = intensity;
    in.facing = facing;
    in.ambient = glm::vec3(0.05f);
    in.diffuse = glm::vec3(0.5f, 0.25f, 1.0f);
    return in;
}

std::string sceneWithToon(const std::string& toon) {
    return R"({"toon": )" + toon + R"(, "objects": [{"mesh": "m.obj"}]})";
}

std::string parseError(const std::string& toon) {
    return errorOf([&] { parseSceneDescription(sceneWithToon(toon), "s.json"); });
}

}  // namespace

TEST(ToonModel, BandsAreFlatAndChangeAtTheirThresholds) {
    const ToonModel m = threeBands();
    for (float i : {0.0f, 0.1f, 0.4f}) EXPECT_EQ(toonModelColor(m, at(i)), kLow) << i;
    for (float i : {0.41f, 0.6f, 0.8f}) EXPECT_EQ(toonModelColor(m, at(i)), kMid) << i;
    for (float i : {0.81f, 0.95f, 1.0f}) EXPECT_EQ(toonModelColor(m, at(i)), kTop) << i;
}

TEST(ToonModel, SoftnessBlendsLinearlyOverItsWidthAndNowhereElse) {
    const ToonModel m = threeBands(0.1f);
    EXPECT_EQ(toonModelColor(m, at(0.34f)), kLow);
    EXPECT_EQ(toonModelColor(m, at(0.46f)), kMid);
    const glm::vec3 middle = toonModelColor(m, at(0.4f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(middle[c], 0.5f * (kLow[c] + kMid[c]), 1e-6f);
    const glm::vec3 quarter = toonModelColor(m, at(0.375f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(quarter[c], 0.75f * kLow[c] + 0.25f * kMid[c], 1e-5f);
}

TEST(ToonModel, LevelBandsUseTheMaterialAndTheLightColourOnLitBandsOnly) {
    ToonModel m;
    ToonModelBand low, high;
    low.level = 0.2f;
    high.above = 0.5f;
    high.level = 1.0f;
    m.bands = {low, high};
    ToonModelInput in = at(0.9f);
    in.lightColor = glm::vec3(1.0f, 0.5f, 0.0f);
    EXPECT_EQ(toonModelColor(m, in), (in.ambient + in.diffuse * 1.0f) * in.lightColor);
    in.intensity = 0.3f;
    EXPECT_EQ(toonModelColor(m, in), in.ambient + in.diffuse * 0.2f);
}

TEST(ToonModel, ShadowColourTakesTheLowestBandAndShadowedPoints) {
    ToonModel m = threeBands(0.2f);
    m.shadowMode = ShadowColorMode::Tint;
    m.shadowColor = glm::vec3(0.5f, 0.5f, 1.0f);
    ToonModelInput in = at(0.1f);
    EXPECT_EQ(toonModelColor(m, in), in.diffuse * m.shadowColor);
    in.intensity = 0.0f;
    in.shadowed = true;
    EXPECT_EQ(toonModelColor(m, in), in.diffuse * m.shadowColor);
    m.shadowMode = ShadowColorMode::Color;
    EXPECT_EQ(toonModelColor(m, in), m.shadowColor);
}

TEST(ToonModel, HighlightIsNeverDarkerThanTheBandUnderItUnlessAsked) {
    ToonModel m = threeBands();
    m.highlight.enabled = true;
    m.highlight.threshold = 0.9f;
    m.highlight.multiplier = 0.5f;  // would darken
    EXPECT_EQ(toonModelColor(m, at(0.95f)), kTop);
    m.highlight.allowDarker = true;
    EXPECT_EQ(toonModelColor(m, at(0.95f)), kTop * 0.5f);
    m.highlight.multiplier = 1.2f;
    EXPECT_EQ(toonModelColor(m, at(0.95f)), kTop * 1.2f);
    EXPECT_EQ(toonModelColor(m, at(0.85f)), kTop);
    EXPECT_EQ(toonModelColor(m, at(0.95f)).r, kTop.r * 1.2f);
    ToonModelInput shadowed = at(0.0f);
    shadowed.shadowed = true;
    EXPECT_EQ(toonModelColor(m, shadowed), kLow);
}

TEST(ToonModel, RimShowsBelowItsFacingThresholdOnTheLitSideOnly) {
    ToonModel m = threeBands();
    m.rim.enabled = true;
    m.rim.threshold = 0.3f;
    m.rim.color = glm::vec3(1.0f, 0.0f, 1.0f);
    EXPECT_EQ(toonModelColor(m, at(0.6f, 0.2f)), m.rim.color);
    EXPECT_EQ(toonModelColor(m, at(0.6f, 0.35f)), kMid);
    EXPECT_EQ(toonModelColor(m, at(0.0f, 0.2f)), kLow);  // unlit
    m.rim.litSideOnly = false;
    EXPECT_EQ(toonModelColor(m, at(0.0f, 0.2f)), m.rim.color);
    m.rim.width = 0.2f;
    const glm::vec3 half = toonModelColor(m, at(0.6f, 0.3f));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(half[c], 0.5f * (kMid[c] + m.rim.color[c]), 1e-6f);
}

TEST(ToonModel, RimPowerRaisesTheFalloffWeightAndOneKeepsTheLinearRim) {
    ToonModel m = threeBands();
    m.rim.enabled = true;
    m.rim.threshold = 0.3f;
    m.rim.width = 0.2f;
    m.rim.color = glm::vec3(1.0f, 0.0f, 1.0f);
    // N.V = 0.25: t = (0.25 - 0.2) / 0.2 = 0.25 across the blend, so the rim's weight is 0.75,
    // and 0.75^2 = 0.5625 with power 2.
    const ToonModelInput in = at(0.6f, 0.25f);
    const glm::vec3 linear = toonModelColor(m, in);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(linear[c], 0.25f * kMid[c] + 0.75f * m.rim.color[c], 1e-6f);
    m.rim.power = 2.0f;
    const glm::vec3 squared = toonModelColor(m, in);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(squared[c], 0.4375f * kMid[c] + 0.5625f * m.rim.color[c], 1e-6f);
    // Power 1 is the rim as it was: the same bits as a model that never heard of a power.
    m.rim.power = 1.0f;
    EXPECT_EQ(toonModelColor(m, in), linear);
    // Inside the threshold's hard part (weight 1) and outside (0), any power leaves the colour.
    m.rim.power = 3.0f;
    EXPECT_EQ(toonModelColor(m, at(0.6f, 0.1f)), m.rim.color);
    EXPECT_EQ(toonModelColor(m, at(0.6f, 0.5f)), kMid);
}

TEST(ToonModel, RampIsReadLinearlyByIntensity) {
    ToonModel m;
    m.ramp = {glm::vec3(0.0f), glm::vec3(0.5f), glm::vec3(1.0f, 0.0f, 0.0f)};
    ToonModelInput in = at(0.25f);
    const glm::vec3 c = toonModelColor(m, in);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], in.ambient[k] + in.diffuse[k] * 0.25f, 1e-6f);
    in.intensity = 1.0f;
    EXPECT_EQ(toonModelColor(m, in), in.ambient + in.diffuse * glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(ToonModel, TheSeedPresetDoesNotUseTheModelAndTheOthersDo) {
    EXPECT_FALSE(presetByName("seed").model.has_value());
    EXPECT_FALSE(presetByName("point").model.has_value());
    const ToonPreset cel = presetByName("cel");
    EXPECT_TRUE(cel.model.has_value());
    EXPECT_TRUE(cel.featureLines);
    EXPECT_FALSE(cel.silhouetteLine);
    EXPECT_TRUE(cel.model->highlight.enabled && cel.model->rim.enabled);
    EXPECT_NE(cel.model->shadowMode, ShadowColorMode::None);
    EXPECT_TRUE(presetByName("soft").model.has_value());
}

TEST(ToonModel, SceneKeysOverrideThePresetAndCelTurnsLinesOn) {
    const SceneDescription d = parseSceneDescription(
        sceneWithToon(R"({"preset": "cel", "softness": 0.05, "rim": {"threshold": 0.4, "litSideOnly": false},
                         "highlight": {"multiplier": 1.3}, "shadowColor": [0.1, 0, 0.2]})"),
        "s.json");
    const ToonModel& m = *d.scene.toon.model;
    EXPECT_EQ(m.softness, 0.05f);
    EXPECT_EQ(m.rim.threshold, 0.4f);
    EXPECT_FALSE(m.rim.litSideOnly);
    EXPECT_FALSE(m.highlight.hasColor);
    EXPECT_EQ(m.highlight.multiplier, 1.3f);
    EXPECT_EQ(m.shadowMode, ShadowColorMode::Color);
    EXPECT_TRUE(d.scene.lines.enabled);
    const SceneDescription noLines =
        parseSceneDescription(R"({"toon": {"preset": "cel"}, "lines": false, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_FALSE(noLines.scene.lines.enabled);
    const SceneDescription bands = parseSceneDescription(
        sceneWithToon(R"({"bands": [{"above": 0, "level": 0.2}, {"above": 0.5, "color": [1, 0, 0]}]})"), "s.json");
    ASSERT_TRUE(bands.scene.toon.model.has_value());
    ASSERT_EQ(bands.scene.toon.model->bands.size(), 2u);
    EXPECT_TRUE(bands.scene.toon.model->bands[1].hasColor);
    EXPECT_EQ(bands.scene.toon.model->bands[0].level, 0.2f);
}

TEST(ToonModel, BadKeysAreOneLineErrorsNamingTheKey) {
    const auto expectError = [](const std::string& toon, const std::string& part) {
        const std::string e = parseError(toon);
        EXPECT_NE(e.find("s.json"), std::string::npos) << e;
        EXPECT_NE(e.find(part), std::string::npos) << toon << " -> " << e;
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    };
    expectError(R"({"rim": {"threshold": 0.3}})", "toon.bands: the general toon model needs");
    expectError(R"({"bands": [{"above": 0.1, "level": 1}]})", "toon.bands[0].above: the first band starts at 0");
    expectError(R"({"bands": [{"above": 0, "level": 1}, {"above": 0, "level": 1}]})", "toon.bands[1].above: must be above");
    expectError(R"({"bands": [{"above": 0, "level": 1, "colour": [1, 1, 1]}]})", "toon.bands[0].colour: unknown key");
    expectError(R"({"bands": [{"above": 0}]})", "exactly one of \"color\" and \"level\"");
    expectError(R"({"bands": [], "softness": 0})", "toon.bands: expected an array of 1 to 16 bands");
    expectError(R"({"preset": "cel", "ramp": "r.png", "bands": [{"above": 0, "level": 1}]})", "toon.ramp: give either");
    expectError(R"({"preset": "soft", "softness": 0.5})", "toon.softness: is wider than the gap");
    expectError(R"({"preset": "cel", "highlight": {"size": 2}})", "toon.highlight.size: unknown key");
    expectError(R"({"preset": "cel", "rim": {"threshold": 2}})", "toon.rim.threshold: must be between 0 and 1");
    expectError(R"({"preset": "cel", "rim": {"power": 0}})", "toon.rim.power: must be in (0, 16]");
    expectError(R"({"preset": "cel", "rim": {"power": "2"}})", "toon.rim.power: expected a number, got a string");
    expectError(R"({"preset": "cel", "shadowColor": [0, 0, 0], "shadowTint": [1, 1, 1]})", "toon.shadowTint: give either");
}

TEST(ToonModel, RampFilesAreReadOnceAndBadOnesAreOneLineErrors) {
    TempDir dir;
    Image8 ramp;
    ramp.width = 3;
    ramp.height = 1;
    ramp.channels = 3;
    ramp.pixels = {0, 0, 0, 255, 128, 0, 255, 255, 255};
    writeImage(ramp, dir.file("ramp.png"));
    const SceneDescription d = parseSceneDescription(sceneWithToon(R"({"ramp": "ramp.png"})"), dir.file("s.json"));
    ToonModel m = *d.scene.toon.model;
    EXPECT_EQ(m.rampPath, dir.file("ramp.png"));
    loadToonRamp(m);
    ASSERT_EQ(m.ramp.size(), 3u);
    EXPECT_EQ(m.ramp[1], glm::vec3(1.0f, 128.0f / 255.0f, 0.0f));

    Image8 square = ramp;
    square.width = 2;
    square.height = 2;
    square.channels = 1;
    square.pixels = {0, 1, 2, 3};
    writeImage(square, dir.file("square.png"));
    ToonModel bad;
    bad.rampPath = dir.file("square.png");
    const std::string e = errorOf([&] { loadToonRamp(bad); });
    EXPECT_NE(e.find("square.png: a toon ramp is a 1-D image (N x 1 or 1 x N pixels), this one is 2 x 2"), std::string::npos) << e;
    bad.rampPath = dir.file("missing.png");
    const std::string missing = errorOf([&] { loadToonRamp(bad); });
    EXPECT_NE(missing.find("missing.png"), std::string::npos) << missing;
    EXPECT_EQ(missing.find('\n'), std::string::npos) << missing;
}
