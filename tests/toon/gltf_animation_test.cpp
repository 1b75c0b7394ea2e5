// glTF animation written in code and read through loadSceneFile: each interpolation's value at
// given times against the spec's formulas worked by hand, the node hierarchy, the camera and the
// lights following their nodes, the animation chosen by name, and the refusals of broken channels.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include "toon/mesh/mesh_file_contents.hpp"
#include "toon/scene/scene_animation.hpp"

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

const double kHalf = std::sqrt(0.5);

int triangleMesh(GltfBuilder& b) {
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int n = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    return b.mesh({{"POSITION", p}, {"NORMAL", n}});
}

// One channel animating `path` of `node` with the given keys; returns the animation's index.
int animate(GltfBuilder& b, int node, const std::string& path, const std::string& interpolation, const std::vector<float>& times,
            const std::vector<glm::vec4>& values, const std::string& name = "") {
    const int input = b.scalars(times);
    int output;
    if (path == "rotation") {
        output = b.vec4s(values);
    } else {
        std::vector<glm::vec3> v3;
        for (const glm::vec4& v : values) v3.emplace_back(v);
        output = b.vec3s(v3);
    }
    json animation = {{"samplers", {{{"input", input}, {"output", output}, {"interpolation", interpolation}}}},
                      {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", path}}}}}}};
    if (!name.empty()) animation["name"] = name;
    b.doc["animations"].push_back(animation);
    return int(b.doc["animations"].size() - 1);
}

// The scene of one animated mesh node, posed at `seconds`; returns object 0's model.
struct Posed {
    LoadedScene loaded;
    Scene at(double seconds) const {
        Scene out = loaded.scene;
        poseScene(*loaded.animation, seconds, loaded.scene, out);
        return out;
    }
};

Posed load(const GltfBuilder& b, const TempDir& dir, const std::string& animation = "") {
    b.writeGltf(dir.file("a.gltf"));
    SceneLoadOptions options;
    options.animationName = animation;
    Posed p{loadSceneFile(dir.file("a.gltf"), options)};
    return p;
}

glm::vec3 origin(const Scene& s, std::size_t object = 0) { return glm::vec3(s.objects[object].model[3]); }

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

std::string errorOf(const GltfBuilder& b, const TempDir& dir) {
    b.writeGltf(dir.file("bad.gltf"));
    try {
        loadSceneFile(dir.file("bad.gltf"));
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(GltfAnimation, LinearTranslationInterpolatesAndHoldsItsEnds) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}, {"translation", {9, 9, 9}}});
    b.scene({node});
    animate(b, node, "translation", "LINEAR", {0.0f, 1.0f, 2.0f}, {{0, 0, 0, 0}, {2, 0, 0, 0}, {2, 4, 0, 0}});
    const Posed p = load(b, dir);
    ASSERT_TRUE(p.loaded.animation);
    EXPECT_DOUBLE_EQ(p.loaded.animation->duration, 2.0);
    expectNear(origin(p.loaded.scene), {9, 9, 9});  // the loaded scene is the rest pose
    expectNear(origin(p.at(0.0)), {0, 0, 0});
    expectNear(origin(p.at(0.5)), {1, 0, 0});
    expectNear(origin(p.at(1.5)), {2, 2, 0});
    expectNear(origin(p.at(-1.0)), {0, 0, 0});  // before the first key: the first
    expectNear(origin(p.at(7.0)), {2, 4, 0});   // past the end: the last pose held
}

TEST(GltfAnimation, StepHoldsEachKeyUntilTheNext) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    animate(b, node, "scale", "STEP", {0.0f, 1.0f}, {{1, 1, 1, 0}, {3, 2, 1, 0}});
    const Posed p = load(b, dir);
    EXPECT_FLOAT_EQ(p.at(0.99).objects[0].model[0][0], 1.0f);
    EXPECT_FLOAT_EQ(p.at(1.0).objects[0].model[0][0], 3.0f);
    EXPECT_FLOAT_EQ(p.at(1.0).objects[0].model[1][1], 2.0f);
}

TEST(GltfAnimation, CubicSplineScalesTheTangentsByTheKeyInterval) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    // Keys at 0 and 2 s: value 0 leaving at 1 unit/s, value 1 arriving at 0 unit/s. Hermite at
    // s = 0.5 over the 2 s interval: 0.5*0 + 2*0.125*1 + 0.5*1 + 2*(-0.125)*0 = 0.75 (0.625 were
    // the tangents not scaled by the interval). At s = 0.25: 0.84375*0 + 2*0.140625*1 + 0.15625*1 = 0.4375.
    animate(b, node, "translation", "CUBICSPLINE", {0.0f, 2.0f},
            {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0},    // key 0: in-tangent, value, out-tangent
             {0, 0, 0, 0}, {1, 0, 0, 0}, {5, 0, 0, 0}});  // key 1 (its out-tangent unused)
    const Posed p = load(b, dir);
    EXPECT_NEAR(origin(p.at(1.0)).x, 0.75f, 1e-6f);
    EXPECT_NEAR(origin(p.at(0.5)).x, 0.4375f, 1e-6f);
    EXPECT_NEAR(origin(p.at(2.0)).x, 1.0f, 1e-6f);
}

TEST(GltfAnimation, RotationsSlerpTheShorterWayAndComposeWithTheParent) {
    TempDir dir;
    GltfBuilder b;
    // The child sits at (2, 0, 0) of a parent that turns 0 -> 90 degrees about +Z over 1 s; the
    // second key is stored negated (the same rotation): slerp must still take the short way.
    const int child = b.node({{"mesh", triangleMesh(b)}, {"translation", {2, 0, 0}}});
    const int parent = b.node({{"children", {child}}, {"translation", {0, 0, 1}}});
    b.scene({parent});
    const float h = float(kHalf);
    animate(b, parent, "rotation", "LINEAR", {0.0f, 1.0f}, {{0, 0, 0, 1}, {0, 0, -h, -h}});
    const Posed p = load(b, dir);
    const float c = std::cos(glm::radians(45.0f)) * 2.0f;
    expectNear(origin(p.at(0.5)), {c, c, 1});  // 45 degrees of the turn
    expectNear(origin(p.at(1.0)), {0, 2, 1});
    // A rotation's key at an angle other than the halfway one: 30 of 90 degrees at a third.
    expectNear(origin(p.at(1.0 / 3.0)), {2.0f * std::cos(glm::radians(30.0f)), 2.0f * std::sin(glm::radians(30.0f)), 1});
}

TEST(GltfAnimation, TheCameraAndTheLightsFollowTheirNodes) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.node({{"mesh", triangleMesh(b)}});
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "cam"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 100}}}}};
    const int camera = b.node({{"camera", 0}, {"translation", {0, 0, 5}}});
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}, {{"type", "directional"}}}}}}};
    const int key = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 3, 0}}});
    const int fill = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    b.scene({mesh, camera, key, fill});
    const int input = b.scalars({0.0f, 1.0f});
    const int moves = b.vec3s({{0, 0, 5}, {4, 0, 5}});
    const int lifts = b.vec3s({{0, 3, 0}, {0, 7, 0}});
    const float h = float(kHalf);
    const int turns = b.vec4s({{0, 0, 0, 1}, {h, 0, 0, h}});  // the directional light's -Z turned to +Y
    b.doc["animations"] = {{{"name", "move"},
                            {"samplers", {{{"input", input}, {"output", moves}}, {{"input", input}, {"output", lifts}}, {{"input", input}, {"output", turns}}}},
                            {"channels",
                             {{{"sampler", 0}, {"target", {{"node", camera}, {"path", "translation"}}}},
                              {{"sampler", 1}, {"target", {{"node", key}, {"path", "translation"}}}},
                              {{"sampler", 2}, {"target", {{"node", fill}, {"path", "rotation"}}}}}}}};
    const Posed p = load(b, dir);
    const Scene rest = p.loaded.scene;
    const Scene end = p.at(1.0);
    expectNear(end.camera.eye, {4, 0, 5});
    expectNear(end.camera.target - end.camera.eye, rest.camera.target - rest.camera.eye);  // it moves, looking the same way
    expectNear(end.keyLight().position, {0, 7, 0});
    ASSERT_EQ(end.lights.size(), 2u);
    expectNear(end.lights[1].direction, {0, 1, 0});
    expectNear(p.at(0.5).camera.eye, {2, 0, 5});
    // A camera given on the command line (--eye) replaces the file's: it is not animated.
    Scene moved = p.loaded.scene;
    moved.camera.eye = {1, 1, 9};
    Scene out = moved;
    poseScene(*p.loaded.animation, 1.0, moved, out);
    EXPECT_EQ(out.camera.eye, glm::vec3(1, 1, 9));
    expectNear(out.keyLight().position, {0, 7, 0});
}

TEST(GltfAnimation, AnimationsAreChosenByNameAndAWrongNameListsThem) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    animate(b, node, "translation", "LINEAR", {0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "walk");
    animate(b, node, "translation", "LINEAR", {0.0f, 4.0f}, {{0, 0, 0, 0}, {0, 8, 0, 0}}, "jump");
    EXPECT_EQ(load(b, dir).loaded.animation->name, "walk");  // the first by default
    const Posed jump = load(b, dir, "jump");
    EXPECT_EQ(jump.loaded.animation->name, "jump");
    EXPECT_DOUBLE_EQ(jump.loaded.animation->duration, 4.0);
    expectNear(origin(jump.at(2.0)), {0, 4, 0});
    try {
        load(b, dir, "run");
        FAIL() << "a wrong name was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("a.gltf") + ": has no animation named \"run\" (its animations: \"walk\", \"jump\")");
    }
    const MeshFileContents info = describeMeshFileContents(dir.file("a.gltf"));
    ASSERT_EQ(info.animations.size(), 2u);
    EXPECT_EQ(info.animations[0], "walk: 1 s, 1 channels (translation), LINEAR (played by default)");
    EXPECT_EQ(info.animations[1], "jump: 4 s, 1 channels (translation), LINEAR");
}

TEST(GltfAnimation, AFileWithoutAnimationsHasNone) {
    TempDir dir;
    GltfBuilder b;
    b.scene({b.node({{"mesh", triangleMesh(b)}})});
    EXPECT_FALSE(load(b, dir).loaded.animation);
}

TEST(GltfAnimation, BrokenChannelsAreRefusedWithOneLineNamingTheFile) {
    TempDir dir;
    const auto broken = [&](const std::vector<float>& times, const std::vector<glm::vec4>& values, const std::string& interpolation) {
        GltfBuilder b;
        const int node = b.node({{"mesh", triangleMesh(b)}});
        b.scene({node});
        animate(b, node, "translation", interpolation, times, values);
        return errorOf(b, dir);
    };
    const std::string file = dir.file("bad.gltf") + ": animation 0 channel 0: sampler 0";
    EXPECT_EQ(broken({0.0f, 1.0f, 2.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "LINEAR"),
              file + " has 3 key times and 2 values (LINEAR needs one per key)");
    EXPECT_EQ(broken({0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "CUBICSPLINE"),
              file + " has 2 key times and 2 values (CUBICSPLINE needs three per key: in-tangent, value, out-tangent)");
    EXPECT_EQ(broken({0.0f, 1.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}, {2, 0, 0, 0}}, "LINEAR"),
              file + ": key times do not increase (key 2 is at 1.000000 s, after 1.000000 s)");
    EXPECT_EQ(broken({0.0f, NAN}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "LINEAR"), file + ": key time 1 is not a finite number");
    EXPECT_EQ(broken({0.0f, 1.0f}, {{0, 0, 0, 0}, {1, NAN, 0, 0}}, "LINEAR"), file + ": value 1 is not a finite number");
    EXPECT_NE(broken({0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "SMOOTH").find("unknown interpolation \"SMOOTH\""), std::string::npos);

    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    animate(b, node, "translation", "LINEAR", {0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}});
    b.doc["animations"][0]["channels"][0]["target"]["node"] = 7;
    EXPECT_EQ(errorOf(b, dir), dir.file("bad.gltf") + ": animation 0 channel 0: targets node 7, but the file has 1");
    b.doc["animations"][0]["channels"][0]["target"]["node"] = node;
    b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_NE(errorOf(b, dir).find("animates node 0, which has a matrix"), std::string::npos);
}

TEST(GltfAnimation, MorphTargetWeightsAreIgnoredWithOneWarning) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    animate(b, node, "translation", "LINEAR", {0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}});
    const int input = b.scalars({0.0f, 1.0f});
    b.doc["animations"][0]["samplers"].push_back({{"input", input}, {"output", input}});
    b.doc["animations"][0]["channels"].push_back({{"sampler", 1}, {"target", {{"node", node}, {"path", "weights"}}}});
    const Posed p = load(b, dir);
    int warned = 0;
    for (const std::string& w : p.loaded.warnings) warned += w.find("1 animation channels of morph-target weights") != std::string::npos;
    EXPECT_EQ(warned, 1);
    expectNear(origin(p.at(1.0)), {1, 0, 0});
}

TEST(GltfAnimation, AJsonSceneObjectPlaysItsGltfAnimationUnderItsOwnTransform) {
    TempDir dir;
    GltfBuilder b;
    const int node = b.node({{"mesh", triangleMesh(b)}});
    b.scene({node});
    animate(b, node, "translation", "LINEAR", {0.0f, 1.0f}, {{0, 0, 0, 0}, {1, 0, 0, 0}}, "walk");
    animate(b, node, "translation", "LINEAR", {0.0f, 2.0f}, {{0, 0, 0, 0}, {0, 4, 0, 0}}, "jump");
    b.writeGltf(dir.file("a.gltf"));
    writeText(dir.file("s.json"), R"({"fps": 12, "objects": [
        {"mesh": "a.gltf", "translate": [0, 0, 10], "animation": "jump"},
        {"mesh": "a.gltf", "translate": [5, 0, 0]}]})");
    const LoadedScene loaded = loadSceneFile(dir.file("s.json"));
    ASSERT_TRUE(loaded.animation);
    EXPECT_DOUBLE_EQ(loaded.animation->fps, 12.0);
    EXPECT_DOUBLE_EQ(loaded.animation->duration, 2.0);  // the longer of the two played
    Scene out = loaded.scene;
    poseScene(*loaded.animation, 1.0, loaded.scene, out);
    expectNear(origin(out, 0), {0, 2, 10});  // "jump" halfway, under the object's translation
    expectNear(origin(out, 1), {6, 0, 0});   // the file's first, "walk", at its end
    // The command line's name plays where the object names none.
    SceneLoadOptions options;
    options.animationName = "jump";
    const LoadedScene named = loadSceneFile(dir.file("s.json"), options);
    out = named.scene;
    poseScene(*named.animation, 1.0, named.scene, out);
    expectNear(origin(out, 1), {5, 2, 0});

    writeText(dir.file("bad.json"), R"({"objects": [{"mesh": "a.gltf", "animation": "run"}]})");
    EXPECT_EQ(errorOf([&] { loadSceneFile(dir.file("bad.json")); }),
              dir.file("a.gltf") + ": has no animation named \"run\" (its animations: \"walk\", \"jump\")");
    writeText(dir.file("ply.json"), "{\"objects\": [{\"mesh\": \"" + sourceDir() + "/scenes/meshes/sphere.ply\", \"animation\": \"walk\"}]}");
    EXPECT_EQ(errorOf([&] { loadSceneFile(dir.file("ply.json")); }),
              dir.file("ply.json") + ": objects[0].animation: the object's mesh is not a glTF file, which alone has animations");
    writeText(dir.file("fps.json"), R"({"fps": -1, "objects": [{"mesh": "a.gltf"}]})");
    EXPECT_NE(errorOf([&] { loadSceneFile(dir.file("fps.json")); }).find("fps: expected frames a second"), std::string::npos);
}
