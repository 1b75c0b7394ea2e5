// The seed's fragment shader as a pure function: every branch and every boundary.
#include <cmath>

#include <gtest/gtest.h>

#include "toon/shading/toon_shading.hpp"
#include <celray/error.hpp>

using namespace celray;

namespace {

// A hit on the view axis: the eye at the origin of view space looks down -z at a point at z = -2.
// The normal is chosen so that N.V and N.L take the given values exactly (up to float rounding).
HitRecord hitWith(float facing, float intensity, bool shadowed = false) {
    // V = (0,0,1). Light direction L = (sin a, 0, cos a) in the x-z plane; the normal is found in
    // closed form so that N.V = facing and N.L = intensity.
    const float a = 1.35f;
    const glm::vec3 light(std::sin(a), 0.0f, std::cos(a));
    const float nz = facing;
    const float nx = (intensity - nz * light.z) / light.x;
    const float ny2 = 1.0f - nx * nx - nz * nz;
    EXPECT_GE(ny2, 0.0f) << "no unit normal has N.V = " << facing << " and N.L = " << intensity;
    HitRecord hit;
    hit.normalView = glm::vec3(nx, std::sqrt(std::fmax(0.0f, ny2)), nz);
    hit.positionView = glm::vec3(0.0f, 0.0f, -2.0f);
    hit.lightView = glm::vec4(light * 7.0f, 1.0f);  // the seed normalises the view-space position
    hit.shadowed = shadowed;
    return hit;
}

Material testMaterial() {
    Material m;
    m.ambientColor = glm::vec3(0.1f, 0.2f, 0.05f);
    m.diffuseColor = glm::vec3(0.6f, 0.4f, 0.8f);
    m.shininess = 2.5f;
    return m;
}

void expectColor(const glm::vec3& actual, const glm::vec3& expected) {
    EXPECT_NEAR(actual.x, expected.x, 1e-5f);
    EXPECT_NEAR(actual.y, expected.y, 1e-5f);
    EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

// Exact boundary tests use hand-built normals whose dot products are exact in float.
HitRecord axisHit(const glm::vec3& normal, const glm::vec3& lightDir) {
    HitRecord hit;
    hit.normalView = normal;
    hit.positionView = glm::vec3(0.0f, 0.0f, -3.0f);
    hit.lightView = glm::vec4(lightDir, 0.0f);
    return hit;
}

}  // namespace

TEST(ToonShading, MidBandIsAmbientPlusDiffuseTimesIntensityTimesPointSeven) {
    const ToonPreset seed = presetByName("seed");
    const Material m = testMaterial();
    const ToonSample s = shadeToon(hitWith(0.8f, 0.5f), m, seed);
    EXPECT_NEAR(s.intensity, 0.5f, 1e-5f);
    EXPECT_EQ(s.band, ToonBand::Mid);
    EXPECT_FALSE(s.silhouette);
    expectColor(s.color, (m.ambientColor + m.diffuseColor * s.intensity) * 0.7f);
}

TEST(ToonShading, LowBandIsScaledByPointThree) {
    const Material m = testMaterial();
    const ToonSample s = shadeToon(hitWith(0.8f, 0.1f), m, presetByName("seed"));
    EXPECT_EQ(s.band, ToonBand::Low);
    expectColor(s.color, (m.ambientColor + m.diffuseColor * s.intensity) * 0.3f);
}

TEST(ToonShading, HighlightMultipliesByShininessAndFallsIntoThePointThreeBranch) {
    // The seed's quirk: intensity > 0.97 scales aux by shininess, and then the else branch applies 0.3.
    const Material m = testMaterial();
    const ToonSample s = shadeToon(hitWith(0.3f, 0.99f), m, presetByName("seed"));
    EXPECT_EQ(s.band, ToonBand::Highlight);
    expectColor(s.color, (m.ambientColor + m.diffuseColor * s.intensity) * m.shininess * 0.3f);
}

TEST(ToonShading, SilhouetteIsBlackInEveryBand) {
    const Material m = testMaterial();
    for (float intensity : {0.05f, 0.5f, 0.99f}) {
        const ToonSample s = shadeToon(hitWith(0.15f, intensity), m, presetByName("seed"));
        EXPECT_TRUE(s.silhouette) << intensity;
        expectColor(s.color, glm::vec3(0.0f));
    }
}

TEST(ToonShading, BackFacingNormalIsSilhouette) {
    const ToonSample s = shadeToon(axisHit(glm::vec3(0, 0, -1), glm::vec3(0, 0, -1)), testMaterial(), presetByName("seed"));
    EXPECT_EQ(s.facing, 0.0f);
    EXPECT_TRUE(s.silhouette);
}

TEST(ToonShading, FacingExactlyAtThresholdIsSilhouette) {
    // N.V <= 0.2 is the line: 0.2 itself is on it. N = (0, sqrt(1 - 0.04), 0.2) has N.V = 0.2 up to rounding,
    // so the boundary is checked with the threshold set to the computed value itself.
    ToonPreset seed = presetByName("seed");
    const HitRecord hit = axisHit(glm::vec3(0.0f, std::sqrt(0.96f), 0.2f), glm::vec3(0, 1, 0));
    const float facing = shadeToon(hit, testMaterial(), seed).facing;
    seed.silhouetteThreshold = facing;
    EXPECT_TRUE(shadeToon(hit, testMaterial(), seed).silhouette);
    seed.silhouetteThreshold = std::nextafter(facing, 0.0f);
    EXPECT_FALSE(shadeToon(hit, testMaterial(), seed).silhouette);
}

TEST(ToonShading, SeedThresholdValuesAreTheReportsNumbers) {
    const ToonPreset seed = presetByName("seed");
    EXPECT_EQ(seed.silhouetteThreshold, 0.2f);
    EXPECT_EQ(seed.bandThreshold, 0.2f);
    EXPECT_EQ(seed.highlightThreshold, 0.97f);
    EXPECT_EQ(seed.midScale, 0.7f);
    EXPECT_EQ(seed.lowScale, 0.3f);
    EXPECT_EQ(seed.lighting, LightingMode::Seed);
    EXPECT_EQ(builtinPresets().front().name, "seed");
}

TEST(ToonShading, IntensityExactlyAtBandThresholdIsLowBand) {
    // intensity > 0.2 is required for the mid band; exactly 0.2 stays low.
    const ToonPreset seed = presetByName("seed");
    EXPECT_EQ(bandOf(0.2f, seed), ToonBand::Low);
    EXPECT_EQ(bandOf(std::nextafter(0.2f, 1.0f), seed), ToonBand::Mid);
}

TEST(ToonShading, IntensityExactlyAtHighlightThresholdIsLowBand) {
    // 0.97 is neither > 0.97 (highlight) nor < 0.97 (mid): the seed's else branch gives 0.3.
    const ToonPreset seed = presetByName("seed");
    EXPECT_EQ(bandOf(0.97f, seed), ToonBand::Low);
    EXPECT_EQ(bandOf(std::nextafter(0.97f, 0.0f), seed), ToonBand::Mid);
    EXPECT_EQ(bandOf(std::nextafter(0.97f, 1.0f), seed), ToonBand::Highlight);
}

TEST(ToonShading, ShadeAtExactThresholdIntensitiesMatchesBranches) {
    // N = L exactly gives intensity 1; scale the light to get exact 0.97 and 0.2 through a custom preset.
    const Material m = testMaterial();
    ToonPreset preset = presetByName("seed");
    const HitRecord hit = axisHit(glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));
    ASSERT_EQ(shadeToon(hit, m, preset).intensity, 1.0f);
    preset.highlightThreshold = 1.0f;  // intensity == threshold: low band, no shininess
    const ToonSample atHighlight = shadeToon(hit, m, preset);
    EXPECT_EQ(atHighlight.band, ToonBand::Low);
    expectColor(atHighlight.color, (m.ambientColor + m.diffuseColor) * 0.3f);
}

TEST(ToonShading, ShadowedPointGetsZeroIntensity) {
    const Material m = testMaterial();
    const ToonSample s = shadeToon(hitWith(0.3f, 0.99f, /*shadowed=*/true), m, presetByName("seed"));
    EXPECT_EQ(s.intensity, 0.0f);
    EXPECT_EQ(s.band, ToonBand::Low);
    expectColor(s.color, m.ambientColor * 0.3f);
}

TEST(ToonShading, SeedLightingIgnoresThePointPointLightingDoesNot) {
    const glm::vec4 lightView(0.0f, 5.0f, 0.0f, 1.0f);
    const glm::vec3 seedA = lightDirectionView(lightView, glm::vec3(0, 0, -1), LightingMode::Seed);
    const glm::vec3 seedB = lightDirectionView(lightView, glm::vec3(3, 0, -1), LightingMode::Seed);
    EXPECT_EQ(seedA, seedB);
    EXPECT_EQ(seedA, glm::vec3(0, 1, 0));
    const glm::vec3 point = lightDirectionView(lightView, glm::vec3(0, 0, -5), LightingMode::Point);
    EXPECT_NEAR(point.y, 5.0f / std::sqrt(50.0f), 1e-6f);
    EXPECT_NEAR(point.z, 5.0f / std::sqrt(50.0f), 1e-6f);
    // A directional light (w = 0) is a direction in both modes.
    EXPECT_EQ(lightDirectionView(glm::vec4(0, 2, 0, 0), glm::vec3(4, 0, -1), LightingMode::Point), glm::vec3(0, 1, 0));
}

TEST(ToonShading, ZeroNormalGivesFiniteBlack) {
    HitRecord hit = axisHit(glm::vec3(0.0f), glm::vec3(0, 0, 1));
    const ToonSample s = shadeToon(hit, testMaterial(), presetByName("seed"));
    EXPECT_TRUE(std::isfinite(s.color.x));
    EXPECT_TRUE(s.silhouette);
}

TEST(ToonShading, QuantizeMatchesUnormConversion) {
    EXPECT_EQ(quantizeUnorm8(-1.0f), 0);
    EXPECT_EQ(quantizeUnorm8(0.0f), 0);
    EXPECT_EQ(quantizeUnorm8(1.0f), 255);
    EXPECT_EQ(quantizeUnorm8(7.0f), 255);
    EXPECT_EQ(quantizeUnorm8(std::nanf("")), 0);
    EXPECT_EQ(quantizeUnorm8(0.5f), 128);  // 127.5 rounds to even: 128
    EXPECT_EQ(quantizeUnorm8(100.0f / 255.0f), 100);
}

TEST(ToonPresets, UnknownPresetNamesTheKnownOnes) {
    try {
        presetByName("anime");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos);
    }
}

// The key light's intensity and cone scale the band intensity before any threshold reads it
// (key_light.hpp): I = max(0, N.L) * intensity * cone.
TEST(ToonShading, TheKeyLightsIntensityAndConeScaleTheBandIntensity) {
    const ToonPreset seed = presetByName("seed");
    const Material m = testMaterial();
    const HitRecord hit = hitWith(0.8f, 0.5f);
    Light light;
    light.intensity = 0.3f;  // 0.5 * 0.3 = 0.15: below the band threshold
    const glm::mat4 identity(1.0f);
    const ToonSample dim = shadeToon(hit, m, seed, glm::vec3(1.0f), lightInView(light, identity));
    EXPECT_NEAR(dim.intensity, 0.15f, 1e-6f);
    EXPECT_EQ(dim.band, ToonBand::Low);
    expectColor(dim.color, (m.ambientColor + m.diffuseColor * dim.intensity) * 0.3f);
    light.intensity = 2.0f;  // 1.0: the highlight
    EXPECT_EQ(shadeToon(hit, m, seed, glm::vec3(1.0f), lightInView(light, identity)).band, ToonBand::Highlight);
    // A spot at the seed light's view-space position, its axis through the shaded point: inside the
    // inner cone the cone is 1; turned 40 degrees away it is 0 (outside a 30 degree cone), and
    // halfway through the falloff it is smoothstep's 0.5.
    const glm::vec3 spotAt(hit.lightView), towardsPoint = glm::normalize(hit.positionView - spotAt);
    light.intensity = 1.0f;
    light.position = spotAt;
    light.type = LightType::Spot;
    light.direction = towardsPoint;
    light.innerAngle = 10.0f;
    light.outerAngle = 30.0f;
    const ToonSample full = shadeToon(hit, m, seed, glm::vec3(1.0f), lightInView(light, identity));
    EXPECT_NEAR(full.intensity, shadeToon(hit, m, seed).intensity, 1e-6f);
    const glm::vec3 side = glm::normalize(glm::cross(towardsPoint, glm::vec3(0, 1, 0)));
    const auto turned = [&](float degrees) {
        const float a = glm::radians(degrees);
        return std::cos(a) * towardsPoint + std::sin(a) * side;
    };
    light.direction = turned(40.0f);
    const ToonSample outside = shadeToon(hit, m, seed, glm::vec3(1.0f), lightInView(light, identity));
    EXPECT_EQ(outside.intensity, 0.0f);
    EXPECT_EQ(outside.band, ToonBand::Low);
    light.direction = turned(std::acos(0.5f * (std::cos(glm::radians(10.0f)) + std::cos(glm::radians(30.0f)))) * 180.0f / 3.14159265f);
    EXPECT_NEAR(shadeToon(hit, m, seed, glm::vec3(1.0f), lightInView(light, identity)).intensity, 0.5f * 0.5f, 1e-4f);
    // The general model reads the same scaled intensity.
    light.type = LightType::Point;
    light.intensity = 0.3f;
    const ToonPreset cel = presetByName("cel");
    EXPECT_EQ(shadeToon(hit, m, cel, glm::vec3(1.0f), lightInView(light, identity)).intensity, shadeToon(hit, m, cel).intensity * 0.3f);
    // The seed's light leaves the intensity bit for bit as it was.
    EXPECT_FALSE(lightInView(Light{}, identity).scales);
}

TEST(ToonShading, AParallelViewReadsNDotVAlongTheViewAxisNotTowardsTheOrigin) {
    // A point off the view axis whose normal faces along +z: a perspective eye at the origin sees it
    // at an angle (N.V = 3/5 from (4, 0, -3)), a parallel view head on (N.V = 1).
    HitRecord hit = axisHit(glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));
    hit.positionView = glm::vec3(4.0f, 0.0f, -3.0f);
    const Material m = testMaterial();
    EXPECT_NEAR(shadeToon(hit, m, presetByName("seed")).facing, 0.6f, 1e-6f);
    hit.parallelView = true;
    EXPECT_EQ(shadeToon(hit, m, presetByName("seed")).facing, 1.0f);
    // A grazing normal: the perspective eye sees it face on, the parallel view on its silhouette.
    hit.normalView = glm::vec3(-1, 0, 0);
    EXPECT_TRUE(shadeToon(hit, m, presetByName("seed")).silhouette);
    hit.parallelView = false;
    EXPECT_FALSE(shadeToon(hit, m, presetByName("seed")).silhouette);
}
