// A host program builds its Scene in code, so no scene-file reader stands between it and the back
// ends: every public entry point (render, render with a kept TraceScene, the passes, renderRaster,
// compare) validates the settings it is given and throws celray::Error naming the field, as the
// file reader would for the same value.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/aovs.hpp>
#include <celray/celray.hpp>
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

Scene smallSphere() {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0), 1.0f, 24, 12), 48, 32);
    scene.source = "host scene";
    return scene;
}

// Every entry point's error for `broken` (empty when one accepted it); a TraceScene built from the
// valid scene stands for a host that keeps its BVH and changes a setting between frames.
std::vector<std::string> errorsAtEveryEntryPoint(const Scene& broken) {
    const Scene valid = smallSphere();
    const TraceScene traced(valid);
    return {errorOf([&] { render(broken); }), errorOf([&] { render(broken, traced); }),
            errorOf([&] { renderWithAovs(broken, traced); }), errorOf([&] { renderRaster(broken); }),
            errorOf([&] { compare(broken); })};
}

void expectEveryEntryPointRefuses(const Scene& broken, const std::string& message) {
    const char* names[] = {"render", "render(scene, traced)", "renderWithAovs", "renderRaster", "compare"};
    const std::vector<std::string> errors = errorsAtEveryEntryPoint(broken);
    for (std::size_t i = 0; i < errors.size(); ++i) EXPECT_EQ(errors[i], message) << names[i];
}

Scene generalModel(std::size_t bands) {
    Scene scene = smallSphere();
    scene.toon.model.emplace();
    for (std::size_t k = 0; k < bands; ++k) scene.toon.model->bands.push_back({float(k) / float(bands + 1), false, {}, 0.5f});
    return scene;
}

}  // namespace

TEST(HostSettingsValidation, TheValidSceneRendersAtEveryEntryPoint) {
    // The baseline: the checks below fail for their setting, not for the scene.
    for (const std::string& e : errorsAtEveryEntryPoint(generalModel(16))) EXPECT_EQ(e, "");
}

TEST(HostSettingsValidation, SeventeenBandsAreRefusedNamingTheField) {
    // The GLSL's arrays hold kMaxToonBands; a host past it used to read beyond them.
    expectEveryEntryPointRefuses(generalModel(17), "host scene: toon.bands: expected an array of 1 to 16 bands, got 17 bands");
}

TEST(HostSettingsValidation, BandsOutOfOrderOrRangeAreRefused) {
    Scene scene = generalModel(3);
    scene.toon.model->bands[2].above = scene.toon.model->bands[1].above;
    expectEveryEntryPointRefuses(scene, "host scene: toon.bands[2].above: must be above the previous band's (bands go from dark to bright)");
    scene = generalModel(3);
    scene.toon.model->bands[1].level = -1.0f;
    expectEveryEntryPointRefuses(scene, "host scene: toon.bands[1].level: must be 0 or more");
    scene = generalModel(3);
    scene.toon.model->rim.enabled = true;
    scene.toon.model->rim.width = std::numeric_limits<float>::quiet_NaN();
    expectEveryEntryPointRefuses(scene, "host scene: toon.rim.width: must be between 0 and 1");
}

TEST(HostSettingsValidation, TheGeneralModelWithoutBandsOrRampIsRefused) {
    expectEveryEntryPointRefuses(generalModel(0),
                                 "host scene: toon.bands: the general toon model needs \"bands\" or \"ramp\" (or a preset that has them: cel, soft)");
}

TEST(HostSettingsValidation, ANegativeLineWidthIsRefused) {
    Scene scene = smallSphere();
    scene.lines.width = -2.0f;
    expectEveryEntryPointRefuses(scene, "host scene: lines.width: must be between 0.25 and 64 pixels");
}

TEST(HostSettingsValidation, ANaNLightPositionIsRefused) {
    Scene scene = smallSphere();
    scene.keyLight().position.y = std::nanf("");
    expectEveryEntryPointRefuses(scene, "host scene: lights[0].position: must be finite");
}

// Every light of Scene::lights is held to the rules of the file's "lights" entries, named by its
// index in the list (the key light is lights[0]).
TEST(HostSettingsValidation, EveryLightIsValidatedNamingItsIndexAndField) {
    Scene scene = smallSphere();
    Light fill;
    fill.type = LightType::Point;
    fill.position = glm::vec3(0.0f, 3.0f, 0.0f);
    scene.lights.push_back(fill);
    for (const std::string& e : errorsAtEveryEntryPoint(scene)) EXPECT_EQ(e, "");
    scene.lights[1].position.x = std::numeric_limits<float>::quiet_NaN();
    expectEveryEntryPointRefuses(scene, "host scene: lights[1].position: must be finite");
    scene.lights[1] = fill;
    scene.lights[1].intensity = -0.5f;
    expectEveryEntryPointRefuses(scene, "host scene: lights[1].intensity: must not be negative");
    scene.lights[1] = fill;
    scene.lights[1].color = glm::vec3(1.0f, -0.1f, 1.0f);
    expectEveryEntryPointRefuses(scene, "host scene: lights[1].color: components must not be negative");
    scene.lights[1] = fill;
    scene.lights[1].type = LightType::Spot;
    scene.lights[1].direction = glm::vec3(0.0f, -1.0f, 0.0f);
    scene.lights[1].innerAngle = 35.0f;  // above the outer 30
    expectEveryEntryPointRefuses(scene, "host scene: lights[1].outerAngle: need 0 <= innerAngle < outerAngle <= 90 (degrees)");
    scene.lights[1].innerAngle = 10.0f;
    scene.lights[1].direction = glm::vec3(0.0f);
    expectEveryEntryPointRefuses(scene, "host scene: lights[1].direction: must not be the zero vector");
    // A direction the light does not use is not read: a point light's may be anything.
    scene.lights[1] = fill;
    scene.lights[1].direction = glm::vec3(0.0f);
    for (const std::string& e : errorsAtEveryEntryPoint(scene)) EXPECT_EQ(e, "");
}

TEST(HostSettingsValidation, TheListNeedsAKeyLightAndAtMostEightLights) {
    Scene scene = smallSphere();
    scene.lights.clear();
    expectEveryEntryPointRefuses(scene, "host scene: lights: empty; the first light is the key light, and one must drive the bands");
    scene.lights.assign(std::size_t(kMaxLights) + 1, Light{});
    expectEveryEntryPointRefuses(scene, "host scene: lights: 9 lights; celray draws at most 8");
}

TEST(HostSettingsValidation, ABuiltTraceSceneRefusesGeometryItCannotTrace) {
    Scene scene = smallSphere();
    scene.objects[0].model[3][0] = 1e30f;  // moved far past the traceable range
    const std::string e = errorOf([&] { TraceScene traced(scene); });
    EXPECT_EQ(e.rfind("host scene: the mesh reaches coordinate", 0) == 0 || e.rfind("host scene: objects[0]", 0) == 0, true) << e;
}
