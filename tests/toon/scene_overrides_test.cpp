// The scene file's styles per object and per material: "lines" and "toon" blocks of a material
// over its object's over the scene's, key by key, and one-line errors naming the file and the key.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"

#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;

TEST(SceneOverrides, AMaterialsLinesMergeOverItsObjectsOverTheScenes) {
    const Scene s = parseSceneDescription(R"({"lines": {"width": 3, "color": [0.1, 0.2, 0.3], "kinds": ["outline"]},
        "objects": [{"mesh": "a.obj", "lines": {"width": 1.5},
                     "materials": [{"diffuseColor": [1, 0, 0]}, {"lines": {"color": [1, 0, 0], "kinds": ["outline", "crease"], "priority": 2}},
                                   {"lines": false}]},
                    {"mesh": "b.obj", "material": {"lines": {"width": 5}}}]})", "s.json").scene;
    const SceneObject& a = s.objects[0];
    EXPECT_FALSE(a.materials[0].lines.has_value());
    ASSERT_TRUE(a.materials[1].lines.has_value());
    EXPECT_EQ(a.materials[1].lines->width, 1.5f) << "the object's width under the material's colour";
    EXPECT_EQ(a.materials[1].lines->color, glm::vec3(1, 0, 0));
    EXPECT_EQ(a.materials[1].lines->kinds, kLineOutline | kLineCrease);
    EXPECT_EQ(a.materials[1].lines->priority, 2);
    EXPECT_FALSE(a.materials[2].lines->enabled);
    EXPECT_EQ(s.objects[1].material.lines->width, 5.0f);
    EXPECT_EQ(s.objects[1].material.lines->color, glm::vec3(0.1f, 0.2f, 0.3f)) << "the scene's colour: the object has no block";
}

TEST(SceneOverrides, ToonBlocksMergeOverTheScenesModel) {
    const Scene s = parseSceneDescription(R"({"toon": {"preset": "cel", "softness": 0.05},
        "objects": [{"mesh": "a.obj", "toon": {"rim": {"enabled": false}, "bands": [{"above": 0, "level": 0.2}, {"above": 0.6, "level": 1}]},
                     "materials": [{}, {"toon": {"shadowColor": [0, 0, 0.3]}}]},
                    {"mesh": "b.obj"}]})", "s.json").scene;
    const SceneObject& a = s.objects[0];
    ASSERT_TRUE(a.toon.has_value());
    EXPECT_FALSE(a.toon->rim.enabled);
    EXPECT_EQ(a.toon->bands.size(), 2u);
    EXPECT_EQ(a.toon->softness, 0.05f) << "the scene's softness where the object gives none";
    EXPECT_FALSE(a.materials[0].toon.has_value());
    ASSERT_TRUE(a.materials[1].toon.has_value());
    EXPECT_EQ(a.materials[1].toon->bands.size(), 2u) << "the object's bands under the material's shadow colour";
    EXPECT_EQ(a.materials[1].toon->shadowMode, ShadowColorMode::Color);
    EXPECT_EQ(s.toonModelOf(a, 0), &*a.toon);  // slot 0 (the mesh is not loaded here: every slot is slot 0)
    EXPECT_EQ(s.toonModelOf(s.objects[1], 0), &*s.toon.model);
    EXPECT_FALSE(s.objects[1].toon.has_value());
}

TEST(SceneOverrides, BadOverridesGetOneLineNamingTheFileAndTheKey) {
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"toon": {"preset": "cel"}, "objects": [{"mesh": "a.obj", "toon": {"ramp": "r.png"}}]})"),
              "scene.json: objects[0].toon.ramp: unknown key (known keys here: bands, softness, shadowColor, shadowTint, highlight, rim)");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"toon": {"preset": "cel"}, "objects": [{"mesh": "a.obj", "toon": {"bandThreshold": 0.3}}]})"),
              "scene.json: objects[0].toon.bandThreshold: unknown key (known keys here: bands, softness, shadowColor, shadowTint, highlight, rim)");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "a.obj", "toon": {"softness": 0.1}}]})"),
              "scene.json: objects[0].toon: a toon override needs a preset with the general toon model (cel, soft); this scene's is \"seed\"");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"toon": {"preset": "cel"}, "objects": [{"mesh": "a.obj", "materials": [{}, {"toon": {"rim": {"power": 0}}}]}]})"),
              "scene.json: objects[0].materials[1].toon.rim.power: must be in (0, 16]");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"toon": {"preset": "cel"}, "objects": [{"mesh": "a.obj", "toon": []}]})"),
              "scene.json: objects[0].toon: expected an object, got an array");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "a.obj", "material": {"lines": {"width": 100}}}]})"),
              "scene.json: objects[0].material.lines.width: must be between 0.25 and 64 pixels");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "a.obj", "materials": [{"lines": {"kinds": ["edge"]}}]}]})"),
              "scene.json: objects[0].materials[0].lines.kinds: unknown line kind \"edge\" (known: outline, crease, depth, material, contour)");
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "a.obj", "material": {"lines": {"colour": [1, 0, 0]}}}]})").rfind(
                  "scene.json: objects[0].material.lines.colour: unknown key (known keys here: enabled, width, color, ", 0),
              0u);
    EXPECT_EQ(celray::testing::sceneDescriptionError(R"({"objects": [{"mesh": "a.obj", "material": {"lines": 3}}]})"),
              "scene.json: objects[0].material.lines: expected true, false or an object of line settings, got an integer");
}
