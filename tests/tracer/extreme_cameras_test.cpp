// Cameras at the edges of what a scene may ask for (issue 15, item 1): clip planes far apart, an eye
// far from the origin, a host's projection with its far plane at infinity. Each once aborted in
// Embree (a non-finite or huge primary ray); now every ray is finite and in range, and the image
// is the one the same view gives at an ordinary scale. Then the documented limits: at each one the
// scene renders, just past it validation refuses it with a message that names what is wrong.
#include <cfloat>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"
#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

Camera lookingAtOrigin(double distance, float near, float far) {
    Camera camera;
    camera.eye = glm::vec3(0.0f, 0.0f, float(distance));
    camera.target = glm::vec3(0.0f);
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.fovy = 40.0f;
    camera.near = near;
    camera.far = far;
    return camera;
}

// A sphere of this radius at the origin, seen by `camera`, 48x32 pixels.
Scene sphereScene(float radius, const Camera& camera) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), radius, 32, 16), 48, 32);
    scene.camera = camera;
    scene.keyLight().setSeedPosition(glm::vec4(0.3f, 1.0f, 0.6f, 0.0f));  // a direction: no coordinate limit applies
    return scene;
}

int coveredPixels(const Framebuffer& fb) {
    int covered = 0;
    for (const PixelRecord& r : fb.records) covered += r.object != kNoHit;
    return covered;
}

void expectFiniteImage(const Framebuffer& fb) {
    for (const glm::vec4& c : fb.color) ASSERT_TRUE(std::isfinite(c.r + c.g + c.b + c.a));
}

void expectEmbreeCanTraceEveryRay(const Camera& camera, int width, int height) {
    const RayCamera rays(camera, width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const PrimaryRay ray = rays.ray(x + 0.5, y + 0.5);
            for (int k = 0; k < 3; ++k) {
                ASSERT_LE(std::fabs(ray.origin[k]), kMaxRayComponent) << x << "," << y;
                ASSERT_LE(std::fabs(ray.direction[k]), kMaxRayComponent) << x << "," << y;
            }
            ASSERT_GT(glm::length(ray.direction), 0.0f);
            ASSERT_TRUE(std::isfinite(ray.tnear) && std::isfinite(ray.tfar));
            ASSERT_LE(ray.tnear, ray.tfar);
            ASSERT_GE(ray.tnear, 0.0f);
        }
    }
}

// The same view at two scales covers the same pixels, but for a few on the rim.
void expectSameCoverage(const Scene& extreme, const Scene& ordinary) {
    const Framebuffer a = renderScene(extreme), b = renderScene(ordinary);
    expectFiniteImage(a);
    const int covered = coveredPixels(a), expected = coveredPixels(b);
    EXPECT_GT(expected, 40);
    EXPECT_NEAR(covered, expected, 4 + expected / 50);
}

}  // namespace

TEST(ExtremeCameras, ClipPlanesFarApartGiveTheOrdinaryImage) {
    // Each of these far / near ratios once aborted: the float projection rounds the far plane's w to
    // zero or nearly so. The sphere lies well inside 0.1 .. 100 as well, so the image is the same.
    const float planes[][2] = {{0.1f, 1e7f}, {1.0f, 1e8f}, {0.01f, 1e6f}, {0.001f, 1e5f}, {0.1f, 3e6f}, {1e-30f, 1e30f}};
    const Scene ordinary = sphereScene(1.0f, lookingAtOrigin(4.0, 0.1f, 100.0f));
    const Framebuffer reference = renderScene(ordinary);
    for (const auto& p : planes) {
        SCOPED_TRACE(std::to_string(p[0]) + " .. " + std::to_string(p[1]));
        const Scene scene = sphereScene(1.0f, lookingAtOrigin(4.0, p[0], p[1]));
        validateScene(scene);
        expectEmbreeCanTraceEveryRay(scene.camera, 48, 32);
        const Framebuffer fb = renderScene(scene);
        expectFiniteImage(fb);
        int differing = 0;
        for (std::size_t i = 0; i < fb.records.size(); ++i) differing += fb.records[i].object != reference.records[i].object;
        EXPECT_LE(differing, 4);
        EXPECT_EQ(coveredPixels(fb), coveredPixels(reference)) << "within a pixel or two";
    }
}

TEST(ExtremeCameras, AFarEyeSeesWhatTheSameViewSeesNearTheOrigin) {
    // An eye at 5e16 with the default planes once aborted; so did 1e16 with far 1 (both past the
    // coordinate limit now, but their rays are still traceable), and 1e8 with far 1e30.
    for (const double distance : {5e16, 1e16}) expectEmbreeCanTraceEveryRay(lookingAtOrigin(distance, 0.1f, 100.0f), 48, 32);
    expectEmbreeCanTraceEveryRay(lookingAtOrigin(1e16, 0.1f, 1.0f), 48, 32);
    const double limit = kMaxViewCoordinate;
    for (const auto& [distance, near, far] : {std::tuple<double, float, float>{limit / 2, 0.1f, 100.0f}, {limit / 10, 0.1f, 1.0f}}) {
        SCOPED_TRACE(distance);
        const Scene scene = sphereScene(1.0f, lookingAtOrigin(distance, near, far));
        validateScene(scene);
        expectEmbreeCanTraceEveryRay(scene.camera, 48, 32);
        const Framebuffer fb = renderScene(scene);
        expectFiniteImage(fb);
        EXPECT_EQ(coveredPixels(fb), 0) << "the sphere lies beyond the far plane";
    }
    // The sphere in view, at three scales up to the geometry limit: a disc of the same size.
    const Scene ordinary = sphereScene(1.0f, lookingAtOrigin(5.0, 1.0f, 10.0f));
    expectSameCoverage(sphereScene(1e7f, lookingAtOrigin(1e8, 1.0f, 1e30f)), sphereScene(1.0f, lookingAtOrigin(10.0, 0.1f, 100.0f)));
    const float radius = kMaxGeometryCoordinate;
    expectSameCoverage(sphereScene(radius, lookingAtOrigin(5.0 * radius, radius, 10.0f * radius)), ordinary);
    expectSameCoverage(sphereScene(radius / 10, lookingAtOrigin(0.5 * radius, 0.1f, radius)), ordinary);
}

TEST(ExtremeCameras, AHostProjectionWithItsFarPlaneAtInfinityTraces) {
    // A host's matrices: far / near = 1e9 rounds the far plane to infinity (w = 0 at z = 1).
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 4), glm::vec3(0), glm::vec3(0, 1, 0));
    const Camera host = Camera::fromMatrices(view, glm::perspective(glm::radians(40.0f), 1.5f, 0.1f, 1e8f));
    expectEmbreeCanTraceEveryRay(host, 48, 32);
    const Camera ordinary = Camera::fromMatrices(view, glm::perspective(glm::radians(40.0f), 1.5f, 0.1f, 100.0f));
    expectSameCoverage(sphereScene(1.0f, host), sphereScene(1.0f, ordinary));
}

TEST(ExtremeCameras, DirectRaysRunThroughTheViewCentreAndBetweenThePlanes) {
    // 17 x 9 pixels: the middle pixel's centre is NDC (0, 0), the view direction.
    Camera camera = lookingAtOrigin(5e16, 0.1f, 100.0f);
    camera.eye = glm::vec3(3e16f, -2e16f, 5e16f);
    camera.target = glm::vec3(1.0f, 2.0f, 3.0f);
    const RayCamera rays(camera, 17, 9);
    ASSERT_FALSE(rays.unprojects()) << "an eye at 5e16 should not be unprojected";
    const PrimaryRay centre = rays.ray(8.5, 4.5);
    const glm::dvec3 towards = glm::normalize(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
    EXPECT_GT(glm::dot(glm::dvec3(centre.direction), towards), 1.0 - 1e-6);
    EXPECT_EQ(centre.origin, camera.eye);
    EXPECT_NEAR(centre.tnear, 0.1, 1e-6);
    EXPECT_NEAR(centre.tfar, 100.0, 1e-4);
    // Off centre the planes lie further along the ray, by 1 / cos of its angle to the view direction.
    const PrimaryRay corner = rays.ray(0.5, 0.5);
    const double cosine = glm::dot(glm::dvec3(corner.direction), towards);
    EXPECT_NEAR(corner.tfar * cosine, 100.0, 1e-3);
    // An ordinary camera keeps the unprojected rays (t from 0 at the near plane to 1 at the far).
    EXPECT_TRUE(RayCamera(lookingAtOrigin(4.0, 0.1f, 100.0f), 17, 9).unprojects());
}

TEST(DocumentedLimits, TheEyeRendersAtTheLimitAndIsRefusedPastIt) {
    const float radius = kMaxGeometryCoordinate;
    const Scene at = sphereScene(radius, lookingAtOrigin(kMaxViewCoordinate, radius, 2.0f * kMaxViewCoordinate));
    validateScene(at);
    expectSameCoverage(at, sphereScene(1.0f, lookingAtOrigin(10.0, 1.0f, 20.0f)));
    const Scene past = sphereScene(radius, lookingAtOrigin(double(kMaxViewCoordinate) * 1.001, radius, 2.0f * kMaxViewCoordinate));
    try {
        validateScene(past);
        FAIL() << "expected a refusal";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("camera: the eye is at coordinate"), std::string::npos) << e.what();
    }
}

TEST(DocumentedLimits, APointLightRendersAtTheLimitAndIsRefusedPastIt) {
    Scene scene = sphereScene(1.0f, lookingAtOrigin(4.0, 0.1f, 100.0f));
    scene.keyLight().setSeedPosition(glm::vec4(kMaxViewCoordinate, kMaxViewCoordinate, -kMaxViewCoordinate, 1.0f));
    validateScene(scene);
    expectFiniteImage(renderScene(scene, /*shadows=*/true));
    scene.keyLight().position.x *= 1.001f;
    try {
        validateScene(scene);
        FAIL() << "expected a refusal";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("lights[0].position: coordinate"), std::string::npos) << e.what();
    }
}

TEST(DocumentedLimits, GeometryRendersAtTheLimitAndIsRefusedPastIt) {
    Scene at = sphereScene(kMaxGeometryCoordinate, lookingAtOrigin(5.0 * kMaxGeometryCoordinate, 0.1f, 1e30f));
    validateScene(at);
    expectSameCoverage(at, sphereScene(1.0f, lookingAtOrigin(5.0, 0.1f, 10.0f)));
    Scene past = at;
    past.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(kMaxGeometryCoordinate * 0.01f, 0.0f, 0.0f));
    try {
        validateScene(past);
        FAIL() << "expected a refusal";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("celray traces geometry within"), std::string::npos) << e.what();
    }
}

TEST(DocumentedLimits, ShadowsAtTheLimitsMatchTheOrdinaryScale) {
    // A sphere over a ground plane and a point light above, at scale 1 and scaled to the limits:
    // the geometry reaching the limit, the light at 0.9 times the eye's, the eye beyond the geometry. The shadow covers
    // the same pixels: shadow rays start off the surface by a scale-aware offset and end short of
    // the light by a finite distance.
    auto scene = [](float scale) {
        TriangleMesh ground = makeGroundPlane(1.0f, 0.0f, 4);
        TriangleMesh sphere = makeSphere(glm::vec3(0.0f, 0.4f, 0.0f), 0.2f, 32, 16);
        Scene s = sceneWithMesh(ground, 48, 32);
        s.objects.push_back(SceneObject{std::make_shared<TriangleMesh>(sphere)});
        for (SceneObject& object : s.objects) object.model = glm::scale(glm::mat4(1.0f), glm::vec3(scale * 0.99f));
        s.camera = lookingAtOrigin(0.0, 0.1f * scale, 10.0f * scale);
        s.camera.eye = glm::vec3(0.0f, 1.5f, 2.5f) * scale;
        s.keyLight().setSeedPosition(glm::vec4(0.0f, 9.0f * scale, 0.0f, 1.0f));
        s.toon.lighting = LightingMode::Point;
        return s;
    };
    auto shadowedPixels = [](const Framebuffer& fb) {
        int shadowed = 0;
        for (const PixelRecord& r : fb.records) shadowed += r.shadowed;
        return shadowed;
    };
    const int expected = shadowedPixels(renderScene(scene(1.0f), /*shadows=*/true));
    EXPECT_GT(expected, 10);
    for (const float scale : {kMaxGeometryCoordinate, 1e-6f}) {
        SCOPED_TRACE(scale);
        const Scene s = scene(scale);
        validateScene(s);
        const Framebuffer fb = renderScene(s, /*shadows=*/true);
        expectFiniteImage(fb);
        EXPECT_NEAR(shadowedPixels(fb), expected, 2);
    }
}

TEST(DocumentedLimits, FieldOfViewAndPlanesRenderAtTheirLimitsAndAreRefusedPast) {
    for (const float fovy : {1e-3f, 179.9f}) {
        SCOPED_TRACE(fovy);
        Camera camera = lookingAtOrigin(4.0, 0.1f, 100.0f);
        camera.fovy = fovy;
        const Scene scene = sphereScene(1.0f, camera);
        validateScene(scene);
        expectEmbreeCanTraceEveryRay(camera, 48, 32);
        expectFiniteImage(renderScene(scene));
    }
    for (const float fovy : {0.0f, 180.0f}) {
        Camera camera = lookingAtOrigin(4.0, 0.1f, 100.0f);
        camera.fovy = fovy;
        EXPECT_THROW(validateScene(sphereScene(1.0f, camera)), Error) << fovy;
    }
    // The planes: any 0 < near < far the float projection holds renders; far = FLT_MAX overflows it.
    const Scene widest = sphereScene(1.0f, lookingAtOrigin(4.0, 1e-30f, 1e37f));
    validateScene(widest);
    expectSameCoverage(widest, sphereScene(1.0f, lookingAtOrigin(4.0, 0.1f, 100.0f)));
    try {
        validateScene(sphereScene(1.0f, lookingAtOrigin(4.0, 1.0f, FLT_MAX)));
        FAIL() << "expected a refusal";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("overflow float"), std::string::npos) << e.what();
    }
}
