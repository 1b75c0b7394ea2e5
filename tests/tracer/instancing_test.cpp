// Instancing (tracer/embree/bvh/geometry_plan.hpp): objects sharing a mesh traced as instances of one
// BVH give the image baking them gives, take memory that grows with the meshes rather than with
// the objects, and a scene too big for the memory limit is refused before anything is built.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include "toon/scene/memory_limit.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// side x side spheres sharing one mesh on a grid, seen from above at an angle, lit so that shadows
// fall on neighbours.
Scene sphereGrid(int side, int width, int height, bool rotate, int segments = 24, int count = 0) {
    auto mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, segments, segments / 2));
    Scene scene;
    scene.source = "grid scene";
    scene.image.width = width;
    scene.image.height = height;
    for (int i = 0; i < (count > 0 ? count : side * side); ++i) {
        SceneObject object;
        object.mesh = mesh;
        const float x = (float(i % side) - 0.5f * float(side - 1)) * 2.25f, z = (float(i / side) - 0.5f * float(side - 1)) * 2.25f;
        object.model = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.1f * float(i % 3), z));
        object.model = glm::scale(object.model, glm::vec3(0.75f + 0.125f * float(i % 3), 1.0f, 0.75f + 0.25f * float(i % 2)));
        if (rotate) object.model = glm::rotate(object.model, 0.3f * float(i), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        if (i % 5 == 0) object.model = glm::scale(object.model, glm::vec3(-1.0f, 1.0f, 1.0f));  // a mirror
        object.material.diffuseColor = glm::vec3(0.3f + 0.1f * float(i % 7), 0.5f, 0.7f - 0.05f * float(i % 5));
        scene.objects.push_back(object);
    }
    const float extent = 1.125f * float(side);
    scene.camera.eye = glm::vec3(0.3f * extent, 1.1f * extent, 1.4f * extent);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 10.0f * extent;
    scene.keyLight().setSeedPosition(glm::vec4(-extent, 2.0f * extent, 0.5f * extent, 1.0f));
    scene.shadows = true;
    return scene;
}

Framebuffer renderWith(const Scene& scene, Instancing rule, std::size_t* instances = nullptr) {
    BuildOptions build;
    build.instancing = rule;
    const TraceScene traced(scene, build);
    if (instances) *instances = traced.instanceCount();
    FramebufferOptions records;
    records.keepRecords = true;
    return renderFramebuffer(scene, traced, RenderOptions{}, records);
}

struct Difference {
    std::size_t records = 0;  // pixels whose object, triangle, band or shadow test differ
    std::size_t shadowed = 0;
    float largest = 0.0f;     // the largest colour difference in any channel
};
Difference compare(const Framebuffer& a, const Framebuffer& b) {
    Difference d;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        const PixelRecord &x = a.records[i], &y = b.records[i];
        const bool same = x.object == y.object && x.primitive == y.primitive && x.band == y.band && x.shadowed == y.shadowed;
        d.records += !same;
        d.shadowed += x.shadowed;
        if (!same) continue;
        const glm::vec4 e = glm::abs(a.color[i] - b.color[i]);
        d.largest = std::fmax(d.largest, std::fmax(e.x, std::fmax(e.y, e.z)));
    }
    return d;
}

}  // namespace

// Instanced, Embree intersects the ray in the mesh's space and the hit's t, u and v round a little
// differently from the baked world-space triangle: colours may differ in the last float bits
// (about 1e-5 here), and a ray through a shared edge or a point on a band threshold may land on
// the other side (1 of 76800 pixels here). The grid has translations,
// non-uniform scales, rotations and mirrors, and shadows between the objects.
TEST(Instancing, ManyObjectsSharingAMeshRenderAlikeInstancedOrBaked) {
    for (bool rotate : {false, true}) {
        const Scene scene = sphereGrid(8, 320, 240, rotate);
        std::size_t bakedInstances = 1, instanced = 0;
        const Framebuffer baked = renderWith(scene, Instancing::Never, &bakedInstances);
        const Framebuffer instances = renderWith(scene, Instancing::Always, &instanced);
        EXPECT_EQ(bakedInstances, 0u);
        EXPECT_EQ(instanced, scene.objects.size());
        const Difference d = compare(baked, instances);
        EXPECT_LE(d.records, baked.records.size() / 5000) << "rotate " << rotate;
        EXPECT_LT(d.largest, 1e-4f) << "rotate " << rotate;
        EXPECT_GT(d.shadowed, std::size_t(500)) << "the grid should cast shadows on itself";
        std::size_t covered = 0;
        for (const PixelRecord& r : baked.records) covered += r.object != kNoHit;
        EXPECT_GT(covered, baked.records.size() / 4);
    }
}

// A fill light's shadow rays go through the same per-lane occlusion as the key light's when the
// scene has instances: the shadows it casts match the baked scene's.
TEST(Instancing, FillLightShadowsMatchInstancedOrBaked) {
    Scene scene = sphereGrid(6, 320, 240, true);
    scene.keyLight().shadows = false;  // only the fill light casts shadows
    Light side;
    side.type = LightType::Directional;
    side.direction = glm::vec3(-1.0f, -0.6f, 0.2f);
    side.color = glm::vec3(0.2f, 0.4f, 0.9f);
    scene.lights.push_back(side);
    const Framebuffer baked = renderWith(scene, Instancing::Never);
    const Framebuffer instances = renderWith(scene, Instancing::Always);
    const Difference d = compare(baked, instances);
    EXPECT_LE(d.records, baked.records.size() / 2000);
    EXPECT_GT(d.shadowed, std::size_t(300)) << "the fill light should cast shadows on the grid";
}

// Instanced, as baked, every pixel depends only on its own rays: any thread count, the same image.
TEST(Instancing, InstancedImagesDoNotDependOnTheThreadCount) {
    const Scene scene = sphereGrid(6, 160, 120, true);
    BuildOptions build;
    build.instancing = Instancing::Always;
    const TraceScene traced(scene, build);
    RenderOptions one, two;
    one.threads = 1;
    two.threads = 2;
    const Framebuffer a = renderFramebuffer(scene, traced, one), b = renderFramebuffer(scene, traced, two);
    ASSERT_EQ(a.color.size(), b.color.size());
    for (std::size_t i = 0; i < a.color.size(); ++i) ASSERT_EQ(a.color[i], b.color[i]) << "pixel " << i;
}

// Auto bakes a mesh until its copies would reach kInstanceFromCopiedTriangles (the bundled scenes:
// at most 9 objects of 9,216 triangles share a mesh) and instances it from there, each mesh on
// its own count.
TEST(Instancing, AutoInstancesAMeshOnceItsCopiesWouldBeMany) {
    // 16,128 triangles: 17 objects copy 258,048 beyond the first, below 2^18; 18 copy 274,176.
    Scene scene = sphereGrid(5, 64, 48, false, 128, 17);
    ASSERT_EQ(scene.objects[0].mesh->triangleCount(), 16128u);
    EXPECT_EQ(TraceScene(scene).instanceCount(), 0u);
    scene = sphereGrid(5, 64, 48, false, 128, 18);
    auto lone = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, 8, 4));
    scene.objects.push_back(SceneObject{lone, glm::mat4(1.0f), Material{}, {}});
    scene.objects.push_back(SceneObject{lone, glm::translate(glm::mat4(1.0f), glm::vec3(3.0f)), Material{}, {}});
    const TraceScene traced(scene);
    EXPECT_EQ(traced.instanceCount(), 18u);  // the grid's mesh, not the small one
    EXPECT_EQ(traced.triangleCount(), 18 * 16128 + 2 * lone->triangleCount());
}

// Baked, Embree's memory grows with the object count; instanced, it grows with the instances'
// small records only: 16 times the objects cost far less than 16 times the memory.
TEST(Instancing, EmbreeMemoryGrowsFarSlowerThanTheObjectCount) {
    const Scene few = sphereGrid(4, 32, 32, true), many = sphereGrid(16, 32, 32, true);
    auto bytes = [](const Scene& scene, Instancing rule) {
        BuildOptions build;
        build.instancing = rule;
        return double(TraceScene(scene, build).embreeBytes());
    };
    const double bakedGrowth = bytes(many, Instancing::Never) / bytes(few, Instancing::Never);
    const double instancedGrowth = bytes(many, Instancing::Always) / bytes(few, Instancing::Always);
    EXPECT_GT(bakedGrowth, 10.0);
    EXPECT_LT(instancedGrowth, 3.0);
    EXPECT_LT(bytes(many, Instancing::Always), bytes(many, Instancing::Never) / 5.0);
}

// The estimate comes before any Embree call: a scene over the limit is refused with what it would
// need, and the same scene instanced fits.
TEST(Instancing, AScenePastTheMemoryLimitIsRefusedWithItsSize) {
    const Scene scene = sphereGrid(16, 32, 32, false);
    BuildOptions build;
    build.instancing = Instancing::Never;
    const std::size_t need = traceMemoryEstimate(scene, build);
    build.memoryLimit = need / 2;
    try {
        const TraceScene traced(scene, build);
        FAIL() << "a scene past its memory limit was built";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("grid scene: the scene needs about ", 0), 0u) << message;
        EXPECT_NE(message.find("256 objects"), std::string::npos) << message;
        EXPECT_NE(message.find("CELRAY_MEMORY_LIMIT"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    build.instancing = Instancing::Always;
    EXPECT_LT(traceMemoryEstimate(scene, build), need / 2);
    EXPECT_EQ(TraceScene(scene, build).instanceCount(), 256u);
    // The estimate is an upper bound of what Embree really took at its peak.
    build.instancing = Instancing::Never;
    build.memoryLimit = 0;
    const TraceScene baked(scene, build);
    EXPECT_GE(baked.estimatedBytes(), baked.embreePeakBytes());
    EXPECT_LT(baked.estimatedBytes(), 4 * baked.embreePeakBytes() + framebufferBytes(32, 32));
}

// CELRAY_MEMORY_LIMIT sets the limit when the options leave it open, and a malformed value says so.
TEST(Instancing, TheEnvironmentSetsTheLimit) {
    const Scene scene = sphereGrid(4, 32, 32, false);
    setenv("CELRAY_MEMORY_LIMIT", "1K", 1);
    EXPECT_THROW(TraceScene{scene}, Error);
    setenv("CELRAY_MEMORY_LIMIT", "4G", 1);
    EXPECT_NO_THROW(TraceScene{scene});
    setenv("CELRAY_MEMORY_LIMIT", "lots", 1);
    try {
        const TraceScene traced(scene);
        FAIL() << "a malformed limit was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("CELRAY_MEMORY_LIMIT: 'lots' is not a size", 0), 0u) << e.what();
    }
    unsetenv("CELRAY_MEMORY_LIMIT");
}
