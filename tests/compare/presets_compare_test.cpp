// Every toon preset on every bundled scene: the raster version (toon.frag GENERAL_MODEL for the general
// model) agrees with the tracer as the seed does: >= 99.9 % of pixels within 1/255, none unexplained.
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/compare.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::vector<std::string> bundledScenes() {
    std::vector<std::string> scenes;
    for (const auto& entry : std::filesystem::directory_iterator(sourceDir() + "/scenes"))
        if (entry.path().extension() == ".json") scenes.push_back(entry.path().string());
    std::sort(scenes.begin(), scenes.end());
    return scenes;
}

// Without what the raster version does not draw (shadows, feature lines), the two back ends agree
// pixel for pixel but for explained differences.
void expectRasterAgreementWithoutShadowsAndLines(Scene& scene, const std::string& what) {
    scene.shadows = false;
    scene.lines.enabled = false;
    for (SceneObject& object : scene.objects) object.lines.reset();
    validateScene(scene);
    const CompareResult result = compare(scene);
    const CompareMetrics& m = result.analysis.metrics;
    EXPECT_GE(m.fraction(m.withinOneLevel + m.count(PixelClass::Texture)), 0.999) << what;
    EXPECT_EQ(m.unexplained(), 0u) << what;
    EXPECT_TRUE(result.passed()) << what;
}

}  // namespace

TEST(PresetsCompare, EveryPresetOnEveryBundledSceneMatchesItsRasterVersion) {
    const std::vector<std::string> scenes = bundledScenes();
    ASSERT_GE(scenes.size(), 2u);
    for (const ToonPreset& preset : builtinPresets()) {
        for (const std::string& path : scenes) {
            SceneLoadOptions load;
            load.width = 640;
            load.height = 360;
            Scene scene = loadSceneFile(path, load).scene;
            scene.toon = preset;
            const std::string what = preset.name + " on " + path;
            // As the preset draws it (cel turns feature lines on): differences are all explained.
            if (preset.featureLines) scene.lines.enabled = true;
            EXPECT_EQ(compare(scene).unexplained, 0u) << what << " with lines " << scene.lines.enabled << ", shadows " << scene.shadows;
            expectRasterAgreementWithoutShadowsAndLines(scene, what);
        }
    }
}

// A rim whose falloff is raised to a power (toon.rim.power) draws the same in toon.frag as in the
// shading source: the raster version agrees with the tracer as the presets do.
TEST(PresetsCompare, ARimWithAPowerMatchesItsRasterVersion) {
    for (const std::string& path : bundledScenes()) {
        SceneLoadOptions load;
        load.width = 640;
        load.height = 360;
        Scene scene = loadSceneFile(path, load).scene;
        scene.toon = presetByName("cel");
        scene.toon.model->rim.threshold = 0.5f;
        scene.toon.model->rim.width = 0.5f;
        scene.toon.model->rim.power = 3.0f;
        // On flat faces too (lowpoly and textured are flat shaded): the power is what is tested here.
        scene.toon.grazingFlat = true;
        expectRasterAgreementWithoutShadowsAndLines(scene, path);
        // And the power shows: the same scene with the linear rim traces otherwise.
        Scene linear = scene;
        linear.toon.model->rim.power = 1.0f;
        EXPECT_NE(render(scene).color, render(linear).color) << path;
    }
}
