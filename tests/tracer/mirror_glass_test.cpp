// Mirrors and glass (Material::mirror, Material::glass, Scene::maxDepth; secondary_rays.hpp): the
// refraction follows Snell's law for a known index, ray by ray and through a tilted glass slab in
// the image; a mirror of 0 and a bounce budget of 0 are the plain toon image bit for bit; the
// budget bounds the bounces between two facing mirrors; a flat mirror shows the mirrored world in
// the toon model; any thread count gives the same bytes; the reflection pass holds the bounces'
// share; bad keys give one-line errors.
#include <cmath>
#include <cstring>
#include <memory>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include "tracer/embree/kernel/secondary_rays.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/aovs.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_preset.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

glm::vec3 rgb(const Framebuffer& fb, int x, int y) { return glm::vec3(fb.color[fb.index(x, y)]); }

bool sameBytes(const Framebuffer& a, const Framebuffer& b) {
    return a.color.size() == b.color.size() && std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0;
}

Material flatColor(const glm::vec3& c) {
    Material m;
    m.ambientColor = c * 0.5f;
    m.diffuseColor = c;
    return m;
}

// A plane facing +z (makeGroundPlane faces +y) or -z, its centre at `at`, turned by `yaw` degrees
// about y.
SceneObject facingPlane(float halfSize, const glm::vec3& at, float yawDegrees, bool towardsMinusZ, const Material& material) {
    SceneObject o;
    o.mesh = std::make_shared<TriangleMesh>(makeGroundPlane(halfSize, 0.0f, 2));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), at);
    m = glm::rotate(m, float(yawDegrees * kPi / 180.0), glm::vec3(0, 1, 0));
    // A turn by a about x takes +y to (0, cos a, sin a).
    m = glm::rotate(m, float((towardsMinusZ ? -90.0 : 90.0) * kPi / 180.0), glm::vec3(1, 0, 0));
    o.model = m;
    o.material = material;
    return o;
}

// Orthographic rays down -z onto a back wall (red for x < 0, blue for x > 0) at z = -5, through a
// glass slab `thickness` thick turned by `tilt` degrees about y (its two faces' normals outward).
Scene slabScene(float tilt, float thickness, float ior) {
    Scene scene = sceneWithMesh(makeGroundPlane(1.0f, 0.0f, 1), 200, 200);
    scene.objects.clear();
    scene.objects.push_back(facingPlane(3.0f, glm::vec3(-3.0f, 0.0f, -5.0f), 0.0f, false, flatColor(glm::vec3(0.8f, 0.1f, 0.1f))));
    scene.objects.push_back(facingPlane(3.0f, glm::vec3(3.0f, 0.0f, -5.0f), 0.0f, false, flatColor(glm::vec3(0.1f, 0.1f, 0.8f))));
    Material glass;
    glass.glass.enabled = true;
    glass.glass.ior = ior;
    const float yaw = float(tilt * kPi / 180.0);
    const glm::vec3 normal(std::sin(yaw), 0.0f, std::cos(yaw));
    scene.objects.push_back(facingPlane(4.0f, normal * (0.5f * thickness), tilt, false, glass));
    scene.objects.push_back(facingPlane(4.0f, -normal * (0.5f * thickness), tilt, true, glass));
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 4.0f;  // 50 px per unit
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 10.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.near = 0.5f;
    scene.camera.far = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0.2f, 0.3f, 1.0f, 0.0f));
    scene.toon.lighting = LightingMode::Point;
    scene.toon.silhouetteLine = false;
    return scene;
}

// The image x (pixels, from the left edge) where the middle row turns from red to blue.
double redToBlueEdge(const Framebuffer& fb) {
    const int y = fb.height / 2;
    for (int x = 1; x < fb.width; ++x) {
        const glm::vec3 a = rgb(fb, x - 1, y), b = rgb(fb, x, y);
        if (a.r > a.b && b.b > b.r) return double(x);  // the boundary between pixel x - 1 and x
    }
    return -1.0;
}

// A unit sphere over a floor at y = 0, lit from the side (+x: the light is its own mirror image
// in the floor), seen from above at an angle.
Scene sphereOverFloor(float mirror) {
    Scene scene = sceneWithMesh(makeGroundPlane(6.0f, 0.0f, 4), 160, 160);
    scene.objects[0].material = flatColor(glm::vec3(0.3f, 0.6f, 0.3f));
    scene.objects[0].material.mirror = mirror;
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f, 1.5f, 0.0f), 1.0f, 64, 32));
    sphere.material = flatColor(glm::vec3(0.9f, 0.5f, 0.2f));
    scene.objects.push_back(sphere);
    scene.camera.eye = glm::vec3(0.0f, 3.0f, 7.0f);
    scene.camera.target = glm::vec3(0.0f, 0.5f, 0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 40.0f;
    scene.keyLight().setSeedPosition(glm::vec4(1.0f, 0.0f, 0.3f, 0.0f));
    scene.toon.lighting = LightingMode::Point;
    scene.toon.silhouetteLine = false;
    return scene;
}

}  // namespace

TEST(MirrorGlass, RefractedRaysFollowSnellsLawAndTheFresnelReflectance) {
    const glm::vec3 n(0.0f, 1.0f, 0.0f);
    for (float ior : {1.33f, 1.5f, 2.4f})
        for (int degrees = 0; degrees <= 85; degrees += 5) {
            const double a = degrees * kPi / 180.0;
            const glm::vec3 d(float(std::sin(a)), -float(std::cos(a)), 0.0f);
            glm::vec3 t(0.0f);
            const float reflected = refractRay(d, n, 1.0f / ior, t);
            ASSERT_LT(reflected, 1.0f);
            // sin(out) = sin(in) / ior, in the plane of incidence, on the far side.
            EXPECT_NEAR(t.x, std::sin(a) / ior, 1e-6) << ior << " " << degrees;
            EXPECT_NEAR(t.z, 0.0f, 1e-7f);
            EXPECT_LT(t.y, 0.0f);
            EXPECT_NEAR(glm::length(t), 1.0f, 1e-6f);
            // Leaving again through a parallel face gives the first direction back.
            glm::vec3 back(0.0f);
            refractRay(t, n, ior, back);
            EXPECT_NEAR(back.x, d.x, 1e-5f);
            EXPECT_NEAR(back.y, d.y, 1e-5f);
        }
    // At normal incidence ((n - 1) / (n + 1))^2; beyond the critical angle everything reflects.
    glm::vec3 t(0.0f);
    EXPECT_NEAR(refractRay(glm::vec3(0, -1, 0), n, 1.0f / 1.5f, t), 0.04f, 1e-6f);
    const double critical = std::asin(1.0 / 1.5);
    const double beyond = critical + 0.01;
    EXPECT_EQ(refractRay(glm::vec3(float(std::sin(beyond)), -float(std::cos(beyond)), 0.0f), n, 1.5f, t), 1.0f);
    EXPECT_LT(refractRay(glm::vec3(float(std::sin(critical - 0.01)), -float(std::cos(critical - 0.01)), 0.0f), n, 1.5f, t), 1.0f);
}

TEST(MirrorGlass, AGlassSlabShiftsTheImageByWhatSnellsLawGives) {
    // Through a slab with parallel faces a ray leaves parallel to itself, moved sideways by
    // thickness * sin(a - b) / cos(b), sin(b) = sin(a) / ior: the red/blue edge behind it moves
    // that far in the image (50 px a unit).
    const float tilt = 40.0f, thickness = 1.0f;
    const Framebuffer none = renderScene(slabScene(0.0f, 0.0f, 1.0f), false, 1);
    for (float ior : {1.33f, 1.5f, 2.0f}) {
        const double a = tilt * kPi / 180.0, b = std::asin(std::sin(a) / ior);
        const double shift = thickness * std::sin(a - b) / std::cos(b) * 50.0;
        const Framebuffer fb = renderScene(slabScene(tilt, thickness, ior), false, 1);
        const double edge = redToBlueEdge(fb);
        ASSERT_GT(edge, 0.0) << ior;
        EXPECT_NEAR(edge - 100.0, shift, 1.0) << "ior " << ior;
    }
    // Plain refraction, no slab: the edge sits in the middle (the flat glass of ior 1 bends nothing).
    EXPECT_NEAR(redToBlueEdge(renderScene(slabScene(tilt, thickness, 1.0f), false, 1)), 100.0, 1.0);
    (void)none;
}

TEST(MirrorGlass, AMirrorOfZeroAndABudgetOfZeroAreThePlainImageBitForBit) {
    const Framebuffer plain = renderScene(sphereOverFloor(0.0f), true, 1);
    Scene zero = sphereOverFloor(0.0f);
    zero.objects[0].material.mirror = 0.0f;
    zero.objects[0].material.mirrorTint = glm::vec3(0.5f);
    EXPECT_TRUE(sameBytes(plain, renderScene(zero, true, 1)));
    Scene noBudget = sphereOverFloor(1.0f);
    noBudget.objects[1].material.glass.enabled = true;
    noBudget.maxDepth = 0;
    EXPECT_TRUE(sameBytes(plain, renderScene(noBudget, true, 1)));
    // And a real mirror changes the floor.
    EXPECT_FALSE(sameBytes(plain, renderScene(sphereOverFloor(0.5f), true, 1)));
}

TEST(MirrorGlass, AFlatMirrorShowsTheMirroredWorldInTheToonModel) {
    // The floor as a full mirror against the sphere mirrored below a floor-less world: the light
    // (along +x, its own mirror image) and each point's N.V agree, so where the first image sees
    // the sphere in the mirror and the second sees the mirrored sphere, the toon colours match.
    const Framebuffer mirrored = renderScene(sphereOverFloor(1.0f), false, 1);
    Scene virtualWorld = sphereOverFloor(0.0f);
    virtualWorld.objects.erase(virtualWorld.objects.begin());
    SceneObject below = virtualWorld.objects[0];
    below.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f, -1.5f, 0.0f), 1.0f, 64, 32));
    virtualWorld.objects.push_back(below);
    const Framebuffer reference = renderScene(virtualWorld, false, 1);
    int compared = 0, equal = 0;
    for (int y = 0; y < 160; ++y)
        for (int x = 0; x < 160; ++x) {
            const PixelRecord& m = mirrored.records[mirrored.index(x, y)];
            const PixelRecord& r = reference.records[reference.index(x, y)];
            if (m.object != 0 || r.object != 1) continue;  // the floor here, the mirrored sphere there
            ++compared;
            const glm::vec3 a = rgb(mirrored, x, y), b = rgb(reference, x, y);
            equal += glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(1e-4f)));
        }
    EXPECT_GT(compared, 800);
    // The comparison's trace-only class reads the records: the floor is marked, the sphere not.
    int marked = 0;
    for (const PixelRecord& r : mirrored.records) {
        if (r.object == 1) EXPECT_FALSE(r.reflected);
        marked += r.object == 0 && r.reflected;
    }
    EXPECT_GT(marked, 1000);
    EXPECT_GT(equal, compared * 97 / 100) << equal << " of " << compared;
}

TEST(MirrorGlass, TheBounceBudgetBoundsTheBouncesBetweenFacingMirrors) {
    // Two facing mirrors, the camera between them looking along the corridor at a slant: every
    // path would bounce for ever; each pixel's bounces stay within maxDepth, and the budget shows.
    Scene scene = sceneWithMesh(makeGroundPlane(1.0f, 0.0f, 1), 64, 64);
    scene.objects.clear();
    Material mirror = flatColor(glm::vec3(0.5f));
    mirror.mirror = 0.8f;
    scene.objects.push_back(facingPlane(20.0f, glm::vec3(0.0f, 0.0f, -2.0f), 0.0f, false, mirror));
    scene.objects.push_back(facingPlane(20.0f, glm::vec3(0.0f, 0.0f, 2.0f), 0.0f, true, mirror));
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 1.0f);
    scene.camera.target = glm::vec3(1.0f, 0.2f, -1.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 40.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 100.0f;
    scene.toon.silhouetteLine = false;
    std::size_t previousRays = 0;
    Framebuffer previous;
    for (int depth = 1; depth <= 5; ++depth) {
        scene.maxDepth = depth;
        const TraceScene traced(scene);
        RenderOptions options;
        options.threads = 1;
        RenderStats stats;
        const Framebuffer fb = renderFramebuffer(scene, traced, options, {}, &stats);
        const std::size_t pixels = 64 * 64;
        EXPECT_LE(stats.secondaryRays, pixels * std::size_t(depth)) << depth;
        EXPECT_GT(stats.secondaryRays, previousRays) << depth;
        if (depth > 1) EXPECT_FALSE(sameBytes(fb, previous)) << depth;
        previousRays = stats.secondaryRays;
        previous = fb;
    }
}

TEST(MirrorGlass, ByteIdenticalForOneTwoAndSevenThreads) {
    Scene scene = sphereOverFloor(0.6f);
    scene.objects[0].material.mirrorTint = glm::vec3(0.9f, 0.95f, 1.0f);
    SceneObject glass;
    glass.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(1.8f, 0.8f, 1.0f), 0.8f, 48, 24));
    glass.material.glass.enabled = true;
    glass.material.glass.tint = glm::vec3(0.8f, 0.9f, 1.0f);
    scene.objects.push_back(glass);
    scene.toon = presetByName("cel");
    ToonAmbientOcclusion& ao = scene.toon.model->ao;
    ao.enabled = true;
    ao.samples = 8;
    const Framebuffer one = renderScene(scene, true, 1);
    EXPECT_TRUE(sameBytes(one, renderScene(scene, true, 2)));
    EXPECT_TRUE(sameBytes(one, renderScene(scene, true, 7)));
}

TEST(MirrorGlass, BadKeysGiveOneLineErrors) {
    const struct {
        const char* json;
        const char* message;
    } cases[] = {
        {R"("material": {"mirror": 1.5})", "s.json: objects[0].material.mirror: "},
        {R"("material": {"mirror": "yes"})", "s.json: objects[0].material.mirror: expected a number"},
        {R"("material": {"mirrorTint": [1, 2, 0]})", "s.json: objects[0].material.mirrorTint: "},
        {R"("material": {"glass": {"ior": 0.5}})", "s.json: objects[0].material.glass.ior: "},
        {R"("material": {"glass": {"iro": 1.5}})", "s.json: objects[0].material.glass.iro: unknown key"},
        {R"("material": {"glass": 1.5})", "s.json: objects[0].material.glass: "},
    };
    for (const auto& c : cases) {
        const std::string json = std::string(R"({"objects": [{"mesh": "m.obj", )") + c.json + "}]}";
        const std::string message = errorOf([&] { parseSceneDescription(json, "s.json"); });
        EXPECT_EQ(message.rfind(c.message, 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos);
    }
    for (const char* depth : {"-1", "17", "2.5"}) {
        const std::string json = std::string(R"({"maxDepth": )") + depth + R"(, "objects": [{"mesh": "m.obj"}]})";
        EXPECT_EQ(errorOf([&] { parseSceneDescription(json, "s.json"); }).rfind("s.json: maxDepth: ", 0), 0u) << depth;
    }
    const SceneDescription d = parseSceneDescription(
        R"({"maxDepth": 7, "objects": [{"mesh": "m.obj", "material": {"mirror": 0.25, "mirrorTint": [1, 0.5, 0], "glass": {"ior": 1.7}}}]})", "s.json");
    EXPECT_EQ(d.scene.maxDepth, 7);
    EXPECT_EQ(d.scene.objects[0].material.mirror, 0.25f);
    EXPECT_EQ(d.scene.objects[0].material.mirrorTint, glm::vec3(1.0f, 0.5f, 0.0f));
    EXPECT_TRUE(d.scene.objects[0].material.glass.enabled);
    EXPECT_EQ(d.scene.objects[0].material.glass.ior, 1.7f);
    EXPECT_EQ(d.scene.objects[0].material.glass.tint, glm::vec3(1.0f));
}

TEST(MirrorGlass, TheReflectionPassIsTheBouncesShareAndOnlyInScenesWithMirrors) {
    Scene scene = sphereOverFloor(0.4f);
    scene.image.aovs = {"reflection", "objectId"};
    const AovRender out = renderWithAovs(scene, TraceScene(scene));
    const std::vector<float>* reflection = out.passes.find("reflection");
    const std::vector<float>* object = out.passes.find("objectId");
    ASSERT_NE(reflection, nullptr);
    ASSERT_NE(object, nullptr);
    int floor = 0;
    for (std::size_t p = 0; p < reflection->size(); ++p) {
        if ((*object)[p] == 0.0f && (*reflection)[p] != 0.0f) {
            EXPECT_NEAR((*reflection)[p], 0.4f, 1e-3f);  // a half float
            ++floor;
        }
        if ((*object)[p] != 0.0f) EXPECT_EQ((*reflection)[p], 0.0f);
    }
    EXPECT_GT(floor, 5000);
    // A scene without a mirror or glass keeps its channels as they were.
    const Scene plain = sphereOverFloor(0.0f);
    Scene all = plain;
    all.image.aovs.clear();
    EXPECT_EQ(renderWithAovs(all, TraceScene(all)).passes.find("reflection"), nullptr);
}
