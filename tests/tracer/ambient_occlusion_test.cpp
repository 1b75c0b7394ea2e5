// Stepped ambient occlusion (toon.ao): a sphere resting on a plane. Every pixel either keeps its
// AO-off colour bit for bit or is exactly that colour times one of the steps' keep factors (the
// steps are clean: no other level appears); the contact ring reaches more than one step while the
// open plane stays untouched; the image is byte-identical for 1 and 2 threads; bad keys give the
// scene file's one-line error.
#include <cstring>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_ao.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 160;

ToonModelBand colorBand(float above, const glm::vec3& color) {
    ToonModelBand b;
    b.above = above;
    b.hasColor = true;
    b.color = color;
    return b;
}

ToonAmbientOcclusion contactOcclusion() {
    ToonAmbientOcclusion ao;
    ao.enabled = true;
    ao.distance = 1.5f;
    ao.samples = 16;
    ao.steps = 3;
    ao.threshold = 0.15f;
    ao.strength = 0.6f;
    return ao;
}

// A unit sphere on the y = 0 plane, seen from above at an angle, lit from above (no shadow rays:
// the occlusion alone darkens). The bands' colours are under 1, so no clamp hides a step.
Scene sphereOnPlane(bool occlusion) {
    Scene scene = sceneWithMesh(makeGroundPlane(6.0f, 0.0f, 4), kSize, kSize);
    SceneObject sphere = scene.objects[0];
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f, 1.0f, 0.0f), 1.0f, 96, 48));
    scene.objects.push_back(sphere);
    scene.camera.eye = glm::vec3(0.0f, 4.0f, 6.0f);
    scene.camera.target = glm::vec3(0.0f, 0.5f, 0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0.3f, 1.0f, 0.2f, 0.0f));
    scene.toon.lighting = LightingMode::Point;
    scene.toon.silhouetteLine = false;
    ToonModel& m = scene.toon.model.emplace();
    m.bands = {colorBand(0.0f, glm::vec3(0.2f, 0.3f, 0.4f)), colorBand(0.5f, glm::vec3(0.5f, 0.6f, 0.7f)),
               colorBand(0.8f, glm::vec3(0.9f, 0.8f, 0.7f))};
    if (occlusion) m.ao = contactOcclusion();
    return scene;
}

glm::vec3 rgb(const Framebuffer& fb, int x, int y) { return glm::vec3(fb.color[fb.index(x, y)]); }

}  // namespace

TEST(AmbientOcclusion, OccludedPixelsTakeOnlyTheSteppedLevelsAndTheRestIsUnchanged) {
    const Framebuffer off = renderScene(sphereOnPlane(false), false, 1);
    const Framebuffer on = renderScene(sphereOnPlane(true), false, 1);
    const ToonAmbientOcclusion ao = contactOcclusion();
    std::set<int> stepsSeen;
    int unchanged = 0, stepped = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec3 a = rgb(off, x, y), b = rgb(on, x, y);
            if (!on.records[on.index(x, y)].occluded) {
                ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a)) << "an unoccluded pixel changed at " << x << ", " << y;
                ++unchanged;
                continue;
            }
            int found = -1;
            for (int k = 1; k <= ao.steps; ++k) {
                const float keep = occlusionKeep(ao, k);
                const glm::vec3 expected(a.r * keep, a.g * keep, a.b * keep);
                if (std::memcmp(&expected, &b, sizeof b) == 0) found = k;
            }
            ASSERT_GE(found, 1) << "an occluded pixel off the steps at " << x << ", " << y;
            stepsSeen.insert(found);
            ++stepped;
        }
    EXPECT_GT(stepped, 200);         // the contact ring and the sphere's underside
    EXPECT_GT(unchanged, stepped);   // the open plane and the sphere's top see the sky
    EXPECT_GE(stepsSeen.size(), 2u);  // the ring darkens in steps toward the contact
    // The steps are the documented factors: 1 - strength * k / steps.
    EXPECT_FLOAT_EQ(occlusionKeep(ao, ao.steps), 1.0f - ao.strength);
    EXPECT_EQ(occlusionKeep(ao, 0), 1.0f);
}

TEST(AmbientOcclusion, ByteIdenticalForOneAndTwoThreads) {
    const Scene scene = sphereOnPlane(true);
    const Framebuffer one = renderScene(scene, false, 1);
    const Framebuffer two = renderScene(scene, false, 2);
    ASSERT_EQ(one.color.size(), two.color.size());
    EXPECT_EQ(0, std::memcmp(one.color.data(), two.color.data(), one.color.size() * sizeof(glm::vec4)));
}

TEST(AmbientOcclusion, BadKeysGiveOneLineErrors) {
    TempDir dir;
    const std::string sphere = sourceDir() + "/scenes/meshes/sphere.ply";
    const struct {
        const char* ao;
        const char* names;
    } cases[] = {
        {R"({"samples": 0})", "toon.ao.samples"},   {R"({"samples": 100000})", "toon.ao.samples"},
        {R"({"distance": -1})", "toon.ao.distance"}, {R"({"distance": 0})", "toon.ao.distance"},
        {R"({"steps": 0})", "toon.ao.steps"},       {R"({"threshold": 0})", "toon.ao.threshold"},
        {R"({"strength": 2})", "toon.ao.strength"},  {R"({"spread": 1})", "spread"},
        {R"({"samples": 2.5})", "toon.ao.samples"},  {R"(7)", "toon.ao"},
    };
    for (const auto& c : cases) {
        const std::string file = dir.file("ao.json");
        writeText(file, R"({"objects": [{"mesh": ")" + sphere + R"("}], "toon": {"preset": "cel", "ao": )" + c.ao + "}}");
        const std::string message = errorOf([&] { loadScene(file); });
        EXPECT_NE(message.find(c.names), std::string::npos) << c.ao << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    // A good block loads, and a block given turns the occlusion on.
    const std::string file = dir.file("good.json");
    writeText(file, R"({"objects": [{"mesh": ")" + sphere + R"("}], "toon": {"preset": "cel", "ao": {"distance": 0.5, "samples": 8}}})");
    const Scene scene = loadScene(file);
    ASSERT_TRUE(scene.toon.model.has_value());
    EXPECT_TRUE(scene.toon.model->ao.enabled);
    EXPECT_EQ(scene.toon.model->ao.samples, 8);
}
