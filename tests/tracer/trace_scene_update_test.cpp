// TraceScene::update (celray/trace.hpp): a kept TraceScene brought to moved objects renders, bit for
// bit, what a TraceScene built fresh from the moved scene renders, for baked and instanced objects,
// with shadows, lines and the render passes; what changed is detected (a model, another mesh, a
// mesh edited in place, an object added); a cancelled update leaves nothing half-way usable.
#include <atomic>
#include <cstring>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A ground plane, a torus and three spheres sharing one mesh, lines on, shadows falling across.
Scene movingScene() {
    Scene scene;
    scene.source = "moving scene";
    scene.image.width = 160;
    scene.image.height = 120;
    auto sphere = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, 24, 12));
    auto torus = std::make_shared<TriangleMesh>(makeTorus(glm::vec3(0.0f), 1.0f, 0.35f, 24, 12));
    auto ground = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, 8, 4));
    scene.objects.push_back({ground, glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -1.6f, 0.0f)), glm::vec3(6.0f, 0.3f, 6.0f))});
    scene.objects.push_back({torus, glm::translate(glm::mat4(1.0f), glm::vec3(1.5f, 0.0f, 0.0f))});
    for (int i = 0; i < 3; ++i) {
        SceneObject object{sphere, glm::translate(glm::mat4(1.0f), glm::vec3(-2.0f + 1.2f * float(i), 0.2f * float(i), -0.5f))};
        object.material.diffuseColor = glm::vec3(0.2f + 0.3f * float(i), 0.6f, 0.4f);
        scene.objects.push_back(object);
    }
    scene.camera.eye = glm::vec3(1.0f, 3.0f, 7.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 50.0f;
    scene.keyLight().setSeedPosition(glm::vec4(-4.0f, 6.0f, 3.0f, 1.0f));
    scene.shadows = true;
    scene.lines.enabled = true;
    return scene;
}

// Moves the torus (baked) and two spheres (instanced when the build instances them) by `step`.
void move(Scene& scene, float step) {
    scene.objects[1].model = glm::rotate(scene.objects[1].model, 0.4f * step, glm::vec3(0.3f, 1.0f, 0.2f));
    scene.objects[2].model = glm::translate(scene.objects[2].model, glm::vec3(0.0f, 0.5f * step, 0.3f * step));
    scene.objects[4].model = glm::scale(glm::rotate(scene.objects[4].model, step, glm::vec3(1.0f, 0.0f, 0.0f)), glm::vec3(1.0f, 1.3f, 0.8f));
}

BuildOptions options(Instancing rule) {
    BuildOptions build;
    build.instancing = rule;
    return build;
}

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0;
}

bool sameBits(const ChannelImage& a, const ChannelImage& b) {
    if (a.names != b.names || a.planes.size() != b.planes.size()) return false;
    for (std::size_t c = 0; c < a.planes.size(); ++c)
        if (a.planes[c].size() != b.planes[c].size() ||
            std::memcmp(a.planes[c].data(), b.planes[c].data(), a.planes[c].size() * sizeof(float)) != 0)
            return false;
    return true;
}

std::size_t differingPixels(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) n += a.color[i] != b.color[i];
    return n;
}

}  // namespace

TEST(TraceSceneUpdate, MovedObjectsRenderAsAFreshBuildBitForBit) {
    for (const Instancing rule : {Instancing::Auto, Instancing::Always, Instancing::Never}) {
        Scene scene = movingScene();
        TraceScene kept(scene, options(rule));
        const Image first = render(scene, kept);
        for (int frame = 1; frame <= 3; ++frame) {
            move(scene, float(frame));
            EXPECT_FALSE(kept.matches(scene));
            EXPECT_EQ(kept.update(scene), TraceUpdate::Refit) << int(rule);
            EXPECT_TRUE(kept.matches(scene));
            const TraceScene fresh(scene, options(rule));
            const Image updated = render(scene, kept), expected = render(scene, fresh);
            EXPECT_TRUE(sameBits(updated, expected)) << "instancing " << int(rule) << ", frame " << frame << ": "
                                                     << differingPixels(updated, expected) << " pixels differ";
            EXPECT_GT(differingPixels(updated, first), updated.color.size() / 50) << "the objects should have moved on screen";
            EXPECT_EQ(kept.sceneScale(), fresh.sceneScale());
            EXPECT_TRUE(sameBits(renderWithAovs(scene, kept).passes, renderWithAovs(scene, fresh).passes)) << int(rule);
        }
        EXPECT_EQ(kept.update(scene), TraceUpdate::Kept);  // nothing moved since
    }
}

TEST(TraceSceneUpdate, AKeptSceneWithOnlyTheCameraMovedIsKept) {
    Scene scene = movingScene();
    TraceScene kept(scene);
    scene.camera.eye = glm::vec3(-3.0f, 2.0f, 6.0f);
    EXPECT_EQ(kept.update(scene), TraceUpdate::Kept);
    EXPECT_TRUE(sameBits(render(scene, kept), render(scene)));
}

TEST(TraceSceneUpdate, ChangedGeometryIsRebuilt) {
    Scene scene = movingScene();
    TraceScene kept(scene);
    const double firstBuild = kept.buildSeconds();

    // Another mesh object for the torus, with the same numbers: rebuilt (Embree reads the old one's triangles).
    scene.objects[1].mesh = std::make_shared<TriangleMesh>(*scene.objects[1].mesh);
    EXPECT_EQ(kept.update(scene), TraceUpdate::Rebuilt);
    EXPECT_TRUE(sameBits(render(scene, kept), render(scene)));

    // The same mesh object edited in place: its positions' hash changed.
    auto edited = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, 24, 12));
    scene.objects[2].mesh = scene.objects[3].mesh = scene.objects[4].mesh = edited;
    EXPECT_EQ(kept.update(scene), TraceUpdate::Rebuilt);
    for (glm::vec3& p : edited->positions) p *= glm::vec3(1.0f, 0.5f, 1.0f);
    EXPECT_TRUE(kept.matches(scene));  // matches() compares objects and models only
    EXPECT_EQ(kept.update(scene), TraceUpdate::Rebuilt);
    EXPECT_TRUE(sameBits(render(scene, kept), render(scene)));
    EXPECT_EQ(kept.update(scene), TraceUpdate::Kept);

    // An object added.
    scene.objects.push_back({edited, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.5f, 1.0f))});
    EXPECT_FALSE(kept.matches(scene));
    EXPECT_NE(errorOf([&] { render(scene, kept); }).find("update the TraceScene"), std::string::npos);
    EXPECT_EQ(kept.update(scene), TraceUpdate::Rebuilt);
    EXPECT_EQ(kept.triangleCount(), TraceScene(scene).triangleCount());
    EXPECT_TRUE(sameBits(render(scene, kept), render(scene)));
    EXPECT_GE(firstBuild, 0.0);
}

TEST(TraceSceneUpdate, ACancelledUpdateIsRebuiltByTheNext) {
    Scene scene = movingScene();
    TraceScene kept(scene);
    move(scene, 1.0f);
    const std::atomic<bool> cancelled{true};
    EXPECT_EQ(errorOf([&] { kept.update(scene, &cancelled); }), "render interrupted");
    EXPECT_FALSE(kept.matches(scene));
    EXPECT_NE(errorOf([&] { render(scene, kept); }).find("update it again"), std::string::npos);
    EXPECT_EQ(kept.update(scene), TraceUpdate::Rebuilt);
    EXPECT_TRUE(sameBits(render(scene, kept), render(scene)));
}

TEST(TraceSceneUpdate, AnInvalidModelIsRefusedAndTheTraceSceneKept) {
    Scene scene = movingScene();
    TraceScene kept(scene);
    const Image before = render(scene, kept);
    Scene bad = scene;
    bad.objects[1].model[0][3] = 0.5f;  // not affine
    EXPECT_FALSE(errorOf([&] { kept.update(bad); }).empty());
    EXPECT_TRUE(kept.matches(scene));
    EXPECT_TRUE(sameBits(render(scene, kept), before));
}
