// The scene file's blocks read one at a time (celray/scene_file.hpp): the same settings as the
// same keys in a file, the file's one-line messages (after "<source>: " and the block's path), and
// nothing changed when the block is refused.
#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>

using namespace celray;

namespace {

const char* kObjects = R"("objects": [{"mesh": "m.ply"}])";

Scene parseFile(const std::string& keys) { return parseSceneDescription("{" + keys + ", " + kObjects + "}", "scene.json").scene; }

template <class Read>
std::string errorOf(Read&& read) {
    try {
        read();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

std::string fileError(const std::string& keys) {
    return errorOf([&] { parseFile(keys); });
}

void expectSameBands(const ToonModel& a, const ToonModel& b) {
    ASSERT_EQ(a.bands.size(), b.bands.size());
    for (std::size_t i = 0; i < a.bands.size(); ++i) {
        EXPECT_EQ(a.bands[i].above, b.bands[i].above);
        EXPECT_EQ(a.bands[i].hasColor, b.bands[i].hasColor);
        EXPECT_EQ(a.bands[i].color, b.bands[i].color);
        EXPECT_EQ(a.bands[i].level, b.bands[i].level);
    }
}

}  // namespace

TEST(SceneBlocks, AToonBlockReadsAsTheFileReadsIt) {
    const char* block = R"({"preset": "cel", "softness": 0.05, "rim": {"threshold": 0.4}, "highlight": {"multiplier": 2}})";
    ToonPreset toon;
    readToonBlock(block, toon, "Toon", "");
    const ToonPreset file = parseFile(std::string("\"toon\": ") + block).toon;
    EXPECT_EQ(toon.name, "cel");
    EXPECT_EQ(toon.lighting, file.lighting);
    EXPECT_EQ(toon.silhouetteLine, file.silhouetteLine);
    expectSameBands(*toon.model, *file.model);
    EXPECT_EQ(toon.model->softness, 0.05f);
    EXPECT_EQ(toon.model->shadowMode, file.model->shadowMode);
    EXPECT_EQ(toon.model->shadowColor, file.model->shadowColor);
    // A block key overrides the preset's key by key: the rim keeps cel's width and colour.
    EXPECT_EQ(toon.model->rim.threshold, 0.4f);
    EXPECT_EQ(toon.model->rim.width, file.model->rim.width);
    EXPECT_EQ(toon.model->rim.color, file.model->rim.color);
    EXPECT_FALSE(toon.model->highlight.hasColor);
    EXPECT_EQ(toon.model->highlight.multiplier, 2.0f);
    EXPECT_EQ(toon.model->highlight.threshold, file.model->highlight.threshold);
}

TEST(SceneBlocks, AToonBlockWithoutAPresetOverridesTheSettingsItIsReadOver) {
    ToonPreset toon;
    readToonBlock(R"({"preset": "soft"})", toon, "Toon", "");
    readToonBlock(R"({"softness": 0.1})", toon, "Toon", "");
    EXPECT_EQ(toon.name, "soft");
    EXPECT_EQ(toon.model->bands.size(), 3u);
    EXPECT_EQ(toon.model->softness, 0.1f);
    // Each block reads over what the ones before it set.
    readToonBlock(R"({"shadowTint": [0.2, 0.3, 0.4]})", toon, "Toon", "");
    EXPECT_EQ(toon.model->softness, 0.1f);
    EXPECT_EQ(toon.model->shadowColor, glm::vec3(0.2f, 0.3f, 0.4f));
    // Naming a preset starts again from it.
    readToonBlock(R"({"preset": "soft"})", toon, "Toon", "");
    EXPECT_EQ(toon.model->softness, presetByName("soft").model->softness);
}

TEST(SceneBlocks, ABadToonBlockGetsTheFilesMessageAndChangesNothing) {
    const std::string bands = R"({"bands": [{"above": 0, "level": 1}, {"above": 0, "level": 0.5}]})";
    ToonPreset toon;
    readToonBlock(R"({"preset": "cel"})", toon, "Toon", "");
    const ToonPreset before = toon;
    const std::string ours = errorOf([&] { readToonBlock(bands, toon, "Toon", "toon"); });
    EXPECT_EQ(ours, "Toon: toon.bands[1].above: must be above the previous band's (bands go from dark to bright)");
    EXPECT_EQ(fileError("\"toon\": " + bands), "scene.json: toon.bands[1].above: must be above the previous band's (bands go from dark to bright)");
    EXPECT_EQ(errorOf([&] { readToonBlock(R"({"rim": {"threshold": 2}})", toon, "Toon", ""); }), "Toon: rim.threshold: must be between 0 and 1");
    EXPECT_EQ(errorOf([&] { readToonBlock(R"({"colour": 1})", toon, "Toon", ""); }).rfind("Toon: colour: unknown key (known keys here: preset, ", 0), 0u);
    expectSameBands(*toon.model, *before.model);
    EXPECT_EQ(toon.model->rim.threshold, before.model->rim.threshold);
}

TEST(SceneBlocks, ALightsListReadsAsTheFilesAndReplacesTheFillLights) {
    const char* list = R"([{"type": "directional", "direction": [0, -1, -1], "color": [1, 0.9, 0.8], "shadows": true},
                           {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "outerAngle": 25, "intensity": 0.5}])";
    Scene scene;
    scene.source = "scene";
    scene.lights.resize(4);
    readLightsBlock(list, scene);
    const Scene file = parseFile(std::string("\"lights\": ") + list);
    EXPECT_EQ(scene.keyLight().seedPosition(), file.keyLight().seedPosition());
    EXPECT_EQ(scene.keyLight().color, file.keyLight().color);
    EXPECT_EQ(scene.keyLight().shadows, file.keyLight().shadows);
    ASSERT_EQ(scene.fillLightCount(), 1u);
    EXPECT_EQ(scene.lights[1].type, LightType::Spot);
    EXPECT_EQ(scene.lights[1].outerAngle, 25.0f);
    EXPECT_EQ(scene.lights[1].intensity, 0.5f);

    const std::string twoKeys = R"([{"type": "point", "position": [1, 2, 3], "key": true}, {"type": "point", "position": [3, 2, 1], "key": true}])";
    const Scene kept = scene;
    EXPECT_EQ(errorOf([&] { readLightsBlock(twoKeys, scene); }),
              "scene: lights[1].key: two key lights (lights[0] is one); only one light drives the bands");
    EXPECT_EQ(fileError("\"lights\": " + twoKeys), "scene.json: lights[1].key: two key lights (lights[0] is one); only one light drives the bands");
    EXPECT_EQ(scene.keyLight().seedPosition(), kept.keyLight().seedPosition());
    EXPECT_EQ(scene.fillLightCount(), 1u);
}

TEST(SceneBlocks, OneLightEntryAloneGetsTheEntryChecks) {
    const Light spot = readLightEntry(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "key": false})", "Light", "");
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_EQ(spot.direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(errorOf([] { readLightEntry(R"({"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "innerAngle": 40})", "Light", ""); }),
              "Light: outerAngle: need 0 <= innerAngle < outerAngle <= 90 (degrees)");
    EXPECT_EQ(errorOf([] { readLightEntry(R"({"type": "directional", "position": [0, 1, 0]})", "Light", ""); }),
              "Light: position: a directional light has no position (give \"direction\")");
}

TEST(SceneBlocks, ImageOutputKeysReadAsTheFilesAndRefuseWhatItRefuses) {
    ImageSettings image;
    readImageOutputBlock(R"({"alpha": true, "colorSpace": "srgb", "filter": {"type": "gaussian"}, "aovs": ["band", "Z"]})", image, "scene",
                         "image");
    EXPECT_TRUE(image.alpha);
    EXPECT_EQ(image.colorSpace, ColorSpace::Srgb);
    EXPECT_EQ(image.filter.type, FilterType::Gaussian);
    EXPECT_EQ(image.filter.width, 3.0f);
    EXPECT_EQ(image.aovs, (std::vector<std::string>{"band", "Z"}));
    readImageOutputBlock(R"({"aovs": ["shadow"]})", image, "scene", "image");
    EXPECT_EQ(image.aovs, std::vector<std::string>{"shadow"});

    const std::string wide = R"({"filter": {"type": "box", "width": 20}})";
    EXPECT_EQ(errorOf([&] { readImageOutputBlock(wide, image, "scene", "image"); }),
              "scene: image.filter.width: filter width 20 is outside [1, 16] pixels");
    EXPECT_EQ(fileError("\"image\": " + wide), "scene.json: image.filter.width: filter width 20 is outside [1, 16] pixels");
    EXPECT_EQ(errorOf([&] { readImageOutputBlock(R"({"alpha": false, "width": 3})", image, "scene", "image"); }),
              "scene: image.width: unknown key (known keys here: alpha, colorSpace, filter, aovs)");
    EXPECT_TRUE(image.alpha);  // unchanged by the refused blocks
    EXPECT_EQ(image.filter.type, FilterType::Gaussian);
}
