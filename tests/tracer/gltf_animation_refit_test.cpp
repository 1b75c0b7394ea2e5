// A glTF animation's frames through one kept TraceScene: posing moves only node transforms, so
// each update refits (never rebuilds) and renders, bit for bit, what a TraceScene built fresh for
// that frame renders, for every instancing rule.
#include <cstring>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/test_support.hpp"
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/trace.hpp>
#include "toon/scene/scene_animation.hpp"

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

// A sphere placed by two children of a parent that turns and rises, one child growing.
void writeAnimatedScene(const std::string& path) {
    const TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 0.6f, 16, 8);
    GltfBuilder b;
    std::vector<std::uint32_t> indices;
    for (const glm::uvec3& t : sphere.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
    const int mesh = b.mesh({{"POSITION", b.positions(sphere.positions)}, {"NORMAL", b.vec3s(sphere.normals)}}, b.indices(indices));
    const int left = b.node({{"mesh", mesh}, {"translation", {-1.2, 0, 0}}});
    const int right = b.node({{"mesh", mesh}, {"translation", {1.2, 0, 0}}});
    const int parent = b.node({{"children", {left, right}}});
    b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.9}, {"znear", 0.1}, {"zfar", 40}}}}};
    const int camera = b.node({{"camera", 0}, {"translation", {0, 0.5, 6}}});
    b.scene({parent, camera});
    const int times = b.scalars({0.0f, 1.0f, 2.0f});
    const float h = std::sqrt(0.5f);
    const int turn = b.vec4s({{0, 0, 0, 1}, {0, h, 0, h}, {0, 1, 0, 0}});
    const int rise = b.vec3s({{0, -0.5f, 0}, {0, 0.5f, 0}, {0, 0, 0}});
    const int grow = b.vec3s({{1, 1, 1}, {1.5f, 0.5f, 1}, {0.8f, 0.8f, 0.8f}});
    b.doc["animations"] = {{{"samplers", {{{"input", times}, {"output", turn}},
                                          {{"input", times}, {"output", rise}, {"interpolation", "STEP"}},
                                          {{"input", times}, {"output", grow}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", parent}, {"path", "rotation"}}}},
                                          {{"sampler", 1}, {"target", {{"node", parent}, {"path", "translation"}}}},
                                          {{"sampler", 2}, {"target", {{"node", right}, {"path", "scale"}}}}}}}};
    b.writeGltf(path);
}

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0;
}

}  // namespace

TEST(GltfAnimationRefit, EachFrameRefitsTheKeptSceneAndRendersAsAFreshBuild) {
    TempDir dir;
    writeAnimatedScene(dir.file("turn.gltf"));
    SceneLoadOptions load;
    load.width = 96;
    load.height = 64;
    const LoadedScene loaded = loadSceneFile(dir.file("turn.gltf"), load);
    ASSERT_TRUE(loaded.animation);
    ASSERT_EQ(loaded.scene.objects.size(), 2u);
    for (const Instancing rule : {Instancing::Auto, Instancing::Always, Instancing::Never}) {
        BuildOptions build;
        build.instancing = rule;
        TraceScene kept(loaded.scene, build);
        Scene frame = loaded.scene;
        Image previous;
        for (const double seconds : {0.0, 0.4, 1.0, 1.7, 2.5}) {
            poseScene(*loaded.animation, seconds, loaded.scene, frame);
            EXPECT_EQ(kept.update(frame), TraceUpdate::Refit) << int(rule) << " at " << seconds << " s";
            const TraceScene fresh(frame, build);
            const Image updated = render(frame, kept);
            EXPECT_TRUE(sameBits(updated, render(frame, fresh))) << int(rule) << " at " << seconds << " s";
            EXPECT_FALSE(sameBits(updated, previous)) << "the frame at " << seconds << " s should differ from the one before";
            previous = updated;
        }
        // Past the end the last pose holds: nothing to do.
        poseScene(*loaded.animation, 9.0, loaded.scene, frame);
        EXPECT_EQ(kept.update(frame), TraceUpdate::Kept);
    }
}
