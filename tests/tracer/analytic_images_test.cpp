// Images whose answer geometry predicts: band edges and the silhouette ring of a sphere lit along
// the view axis, and the shadow a sphere casts on a plane.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 401;  // odd, so the middle row's pixel centres lie on the view axis
constexpr float kRadius = 1.0f;
constexpr float kDistance = 5.0f;
constexpr float kFovy = 30.0f;

double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((f(lo) < 0) == (f(mid) < 0)) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

// Horizontal pixel coordinate (continuous, from the left edge) of the sphere point whose normal makes
// angle acos(c) with the view axis, in the x-z plane.
double pixelOfNormalCosine(double c) {
    const double s = std::sqrt(1.0 - c * c);
    const double x = kRadius * s, depth = kDistance - kRadius * c;
    const double ndc = (x / depth) / std::tan(glm::radians(double(kFovy)) / 2.0);
    return (ndc + 1.0) / 2.0 * kSize;
}

// Facing value max(0, N.V) at that point, with V from the point to the eye.
double facingAtNormalCosine(double c) {
    return (kDistance * c - kRadius) / std::sqrt(kRadius * kRadius + kDistance * kDistance - 2.0 * kRadius * kDistance * c);
}

Scene sphereOnAxis() {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), kRadius, 512, 256), kSize, kSize);
    scene.camera.eye = glm::vec3(0, 0, kDistance);
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = kFovy;
    scene.camera.near = 0.5f;
    scene.camera.far = 20.0f;
    // Behind the eye on the view axis: in the seed's lighting the view-space light position (0, 0, 10)
    // is the direction (0, 0, 1), so intensity is the normal's view-space z.
    scene.keyLight().setSeedPosition(glm::vec4(0, 0, kDistance + 10.0f, 1.0f));
    return scene;
}

// First pixel, walking right from the centre along the middle row, for which the predicate holds.
int firstPixelFromCentre(const Framebuffer& fb, const std::function<bool(const PixelRecord&)>& predicate) {
    const int y = kSize / 2;
    for (int x = kSize / 2; x < kSize; ++x)
        if (predicate(fb.records[fb.index(x, y)])) return x;
    return -1;
}

// The boundary lies between the last pixel centre inside and the first outside: the first pixel
// outside has its centre within one pixel past the predicted position.
void expectEdgeAt(int firstOutside, double predicted, const char* what) {
    ASSERT_GE(firstOutside, 0) << what << ": no transition found";
    const double centre = firstOutside + 0.5;
    EXPECT_NEAR(centre, predicted, 1.0) << what << ": predicted edge at pixel " << predicted;
}

}  // namespace

TEST(AnalyticSphere, BandEdgesAndSilhouetteRingAtPredictedRadii) {
    const Framebuffer fb = renderScene(sphereOnAxis());

    expectEdgeAt(firstPixelFromCentre(fb, [](const PixelRecord& r) { return r.band != ToonBand::Highlight; }),
                 pixelOfNormalCosine(0.97), "highlight edge (N.L = 0.97)");
    expectEdgeAt(firstPixelFromCentre(fb, [](const PixelRecord& r) { return r.band == ToonBand::Low; }),
                 pixelOfNormalCosine(0.2), "low band edge (N.L = 0.2)");
    const double silhouetteCosine = bisect([](double c) { return facingAtNormalCosine(c) - 0.2; }, 0.2, 1.0);
    expectEdgeAt(firstPixelFromCentre(fb, [](const PixelRecord& r) { return r.silhouette; }),
                 pixelOfNormalCosine(silhouetteCosine), "silhouette ring (N.V = 0.2)");
    // The outline of the sphere: the ray tangent to it.
    const double tangentCosine = kRadius / kDistance;
    expectEdgeAt(firstPixelFromCentre(fb, [](const PixelRecord& r) { return r.object == kNoHit; }),
                 pixelOfNormalCosine(tangentCosine), "coverage edge");
}

TEST(AnalyticSphere, ColoursFollowTheBands) {
    Scene scene = sphereOnAxis();
    const Material& m = scene.objects[0].material;
    const Framebuffer fb = renderScene(scene);
    const int y = kSize / 2;
    for (int x = kSize / 2; x < kSize; ++x) {
        const PixelRecord& r = fb.records[fb.index(x, y)];
        const glm::vec3 c(fb.color[fb.index(x, y)]);
        if (r.object == kNoHit) {
            EXPECT_EQ(c, scene.image.background);
            continue;
        }
        glm::vec3 expected = m.ambientColor + m.diffuseColor * r.intensity;
        if (r.silhouette) expected = glm::vec3(0.0f);
        if (r.band == ToonBand::Highlight) expected *= m.shininess * 0.3f;
        else if (r.band == ToonBand::Mid) expected *= 0.7f;
        else expected *= 0.3f;
        EXPECT_NEAR(c.r, expected.r, 1e-5f) << "pixel " << x;
        EXPECT_NEAR(c.g, expected.g, 1e-5f) << "pixel " << x;
        EXPECT_NEAR(c.b, expected.b, 1e-5f) << "pixel " << x;
    }
}

namespace {

struct ShadowSetup {
    float sphereRadius = 0.5f;
    float sphereHeight = 1.5f;
};

Scene sphereAbovePlane(const ShadowSetup& setup, const glm::vec4& light, LightingMode lighting) {
    Scene scene = sceneWithMesh(makeGroundPlane(4.0f, 0.0f, 8), 320, 240);
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0, setup.sphereHeight, 0), setup.sphereRadius, 256, 128));
    scene.objects.push_back(sphere);
    scene.camera.eye = glm::vec3(0.0f, 5.0f, 4.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.5f);
    scene.camera.fovy = 40.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 30.0f;
    scene.keyLight().setSeedPosition(light);
    scene.toon.lighting = lighting;
    return scene;
}

// For every pixel that sees the plane, the plane point (from the primary ray) is shadowed exactly
// when it lies inside the predicted disc; a band of `tolerance` around the disc's rim is not judged,
// since the sphere is a polygon there.
void expectShadowDisc(const Scene& scene, double discRadius, double tolerance) {
    const Framebuffer fb = renderScene(scene, /*shadows=*/true);
    const RayCamera camera(scene.camera, scene.image.width, scene.image.height);
    int inside = 0, judged = 0, wrong = 0;
    for (int y = 0; y < fb.height; ++y) {
        for (int x = 0; x < fb.width; ++x) {
            const PixelRecord& r = fb.records[fb.index(x, y)];
            if (r.object != 0) continue;  // the plane is object 0
            const PrimaryRay ray = camera.ray(x + 0.5, (fb.height - 1 - y) + 0.5);
            const double t = -double(ray.origin.y) / double(ray.direction.y);
            const double px = ray.origin.x + t * ray.direction.x, pz = ray.origin.z + t * ray.direction.z;
            const double distance = std::sqrt(px * px + pz * pz);
            if (std::fabs(distance - discRadius) < tolerance) continue;
            ++judged;
            const bool predicted = distance < discRadius;
            inside += predicted;
            if (predicted != r.shadowed) ++wrong;
        }
    }
    EXPECT_GT(inside, 200) << "the shadow disc should be visible";
    EXPECT_GT(judged, 20000);
    EXPECT_EQ(wrong, 0);
}

}  // namespace

TEST(AnalyticShadow, DirectionalLightCastsDiscOfSphereRadiusBelowIt) {
    const ShadowSetup setup;
    // w = 0: a direction straight down from above; the disc has the sphere's own radius.
    expectShadowDisc(sphereAbovePlane(setup, glm::vec4(0, 1, 0, 0), LightingMode::Seed), setup.sphereRadius, 0.02);
}

TEST(AnalyticShadow, PointLightCastsTheTangentConesDisc) {
    const ShadowSetup setup;
    const double lightHeight = 5.0;
    const double d = lightHeight - setup.sphereHeight;
    const double disc = lightHeight * std::tan(std::asin(setup.sphereRadius / d));
    expectShadowDisc(sphereAbovePlane(setup, glm::vec4(0, lightHeight, 0, 1), LightingMode::Point), disc, 0.03);
}

TEST(AnalyticShadow, ShadowsOffLeaveThePlaneLit) {
    const Scene scene = sphereAbovePlane(ShadowSetup{}, glm::vec4(0, 1, 0, 0), LightingMode::Seed);
    const Framebuffer fb = renderScene(scene, /*shadows=*/false);
    for (const PixelRecord& r : fb.records) EXPECT_FALSE(r.shadowed);
}

TEST(AnalyticShadow, ShadowedPointsFallToTheLowestBandAndLitOnesKeepTheirs) {
    const Scene scene = sphereAbovePlane(ShadowSetup{}, glm::vec4(0, 1, 0, 0), LightingMode::Seed);
    const Framebuffer lit = renderScene(scene, false);
    const Framebuffer shadowed = renderScene(scene, true);
    int changed = 0;
    for (std::size_t i = 0; i < lit.records.size(); ++i) {
        if (shadowed.records[i].shadowed) {
            ++changed;
            EXPECT_EQ(shadowed.records[i].band, ToonBand::Low);
            EXPECT_EQ(shadowed.records[i].intensity, 0.0f);
        } else {
            EXPECT_EQ(lit.color[i], shadowed.color[i]) << "pixel " << i;
        }
    }
    EXPECT_GT(changed, 0);
}
