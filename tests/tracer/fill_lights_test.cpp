// Lights beyond the key light (toon/shading/fill_light.hpp): where each one's flat step falls on a
// sphere, a spot cone's edge on a plane, a blocked fill light's shadow, and byte-identical images
// for any thread count.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/shading/fill_light.hpp"
#include "tracer/embree/kernel/ray_camera.hpp"
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 401;
constexpr float kRadius = 1.0f, kDistance = 5.0f, kFovy = 30.0f;

// The sphere of analytic_images_test, lit along the view axis by the key light.
Scene sphereOnAxis() {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), kRadius, 512, 256), kSize, kSize);
    scene.camera.eye = glm::vec3(0, 0, kDistance);
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = kFovy;
    scene.camera.near = 0.5f;
    scene.camera.far = 20.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0, 0, kDistance + 10.0f, 1.0f));
    return scene;
}

// Horizontal pixel coordinate of the middle-row sphere point whose normal's x component is nx.
double pixelOfNormalX(double nx) {
    const double c = std::sqrt(1.0 - nx * nx);  // the normal's z, towards the eye
    const double x = kRadius * nx, depth = kDistance - kRadius * c;
    return ((x / depth) / std::tan(glm::radians(double(kFovy)) / 2.0) + 1.0) / 2.0 * kSize;
}

Light sideLight() {
    Light fill;
    fill.type = LightType::Directional;
    fill.direction = glm::vec3(-1, 0, 0);  // travelling towards -x: it lights the +x side
    fill.color = glm::vec3(0.25f, 0.5f, 1.0f);
    fill.intensity = 0.5f;
    return fill;
}

glm::vec3 added(const Framebuffer& with, const Framebuffer& without, int x, int y) {
    return glm::vec3(with.color[with.index(x, y)]) - glm::vec3(without.color[without.index(x, y)]);
}

}  // namespace

TEST(FillLights, SideLightLightsTheHemispherePartPastTheBandThreshold) {
    Scene scene = sphereOnAxis();
    const Framebuffer without = renderScene(scene);
    scene.lights.push_back(sideLight());
    const Framebuffer with = renderScene(scene);
    const glm::vec3 full = scene.objects[0].material.diffuseColor * sideLight().color * sideLight().intensity;
    const float b = scene.toon.bandThreshold;
    const int y = kSize / 2;
    // Left of the centre the normal faces away from the light: nothing is added there.
    for (int x = 0; x <= kSize / 2; ++x) EXPECT_EQ(added(with, without, x, y), glm::vec3(0.0f)) << "pixel " << x;
    // Right of it: nothing up to N.L = b, the full term from b + width on, until the N.V line.
    const double start = pixelOfNormalX(b), end = pixelOfNormalX(b + kFillStepWidth);
    int firstLit = -1, fullyLit = 0;
    for (int x = kSize / 2; x < kSize; ++x) {
        const PixelRecord& r = with.records[with.index(x, y)];
        if (r.object == kNoHit || r.silhouette) break;
        const glm::vec3 a = added(with, without, x, y);
        if (firstLit < 0 && a.b > 0.0f) firstLit = x;
        if (x + 0.5 < start - 1.0) {
            EXPECT_EQ(a, glm::vec3(0.0f)) << "pixel " << x;
        }
        if (x + 0.5 > end + 1.0) {
            ++fullyLit;
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], full[c], 1e-5f) << "pixel " << x;
        }
    }
    EXPECT_NEAR(firstLit + 0.5, start, 1.0) << "the step starts where N.L = bandThreshold";
    EXPECT_GT(fullyLit, 20);
    // The key light's bands are the same with and without the fill light.
    for (std::size_t i = 0; i < with.records.size(); ++i) ASSERT_EQ(with.records[i].band, without.records[i].band);
}

namespace {

// A plane seen from straight above, lit dimly by a directional key light from above.
Scene planeFromAbove() {
    Scene scene = sceneWithMesh(makeGroundPlane(4.0f, 0.0f, 16), 321, 321);
    scene.camera.eye = glm::vec3(0, 10, 0);
    scene.camera.target = glm::vec3(0);
    scene.camera.up = glm::vec3(0, 0, -1);
    scene.camera.fovy = 30.0f;
    scene.camera.near = 1.0f;
    scene.camera.far = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(0, 1, 0, 0));
    return scene;
}

// The plane point (x, z) each pixel's primary ray hits.
glm::dvec2 planePoint(const RayCamera& camera, const Framebuffer& fb, int x, int y) {
    const PrimaryRay ray = camera.ray(x + 0.5, (fb.height - 1 - y) + 0.5);
    const double t = -double(ray.origin.y) / double(ray.direction.y);
    return {ray.origin.x + t * ray.direction.x, ray.origin.z + t * ray.direction.z};
}

}  // namespace

TEST(FillLights, SpotConeEdgesLieAtThePredictedRadii) {
    Scene scene = planeFromAbove();
    const Framebuffer without = renderScene(scene);
    Light spot;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(0, 2, 0);
    spot.direction = glm::vec3(0, -1, 0);
    spot.innerAngle = 20.0f;
    spot.outerAngle = 30.0f;
    spot.color = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.lights.push_back(spot);
    const Framebuffer with = renderScene(scene);
    const RayCamera camera(scene.camera, scene.image.width, scene.image.height);
    const double height = 2.0, inner = height * std::tan(glm::radians(20.0)), outer = height * std::tan(glm::radians(30.0));
    const float diffuse = scene.objects[0].material.diffuseColor.g;
    int inside = 0, ring = 0, outside = 0;
    for (int y = 0; y < with.height; ++y) {
        for (int x = 0; x < with.width; ++x) {
            if (with.records[with.index(x, y)].object != 0) continue;
            const double r = glm::length(planePoint(camera, with, x, y));
            const glm::vec3 a = added(with, without, x, y);
            EXPECT_EQ(a.r, 0.0f);
            EXPECT_EQ(a.b, 0.0f);
            const double cosine = height / std::sqrt(height * height + r * r);
            const double predicted = diffuse * glslSmoothstep(std::cos(glm::radians(30.0f)), std::cos(glm::radians(20.0f)), float(cosine));
            if (r < inner - 0.01) {
                ++inside;
                EXPECT_NEAR(a.g, diffuse, 1e-6f) << "full light inside the inner cone, r = " << r;
            } else if (r > outer + 0.01) {
                ++outside;
                EXPECT_EQ(a.g, 0.0f) << "no light outside the outer cone, r = " << r;
            } else {
                ++ring;
                EXPECT_NEAR(a.g, predicted, 2e-3) << "the smooth falloff between the cones, r = " << r;
            }
        }
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(ring, 1000);
    EXPECT_GT(outside, 1000);
}

namespace {

// A sphere above the plane; the fill light shines straight down and casts the only shadow.
Scene sphereAbovePlaneWithFill() {
    Scene scene = planeFromAbove();
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0, 1.5f, 0), 0.5f, 256, 128));
    scene.objects.push_back(sphere);
    scene.camera.eye = glm::vec3(0.0f, 5.0f, 4.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.5f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.keyLight().setSeedPosition(glm::vec4(1, 1, 1, 0));
    scene.keyLight().shadows = false;  // the key light casts none here
    Light down;
    down.type = LightType::Directional;
    down.direction = glm::vec3(0, -1, 0);
    down.color = glm::vec3(0.0f, 0.0f, 1.0f);
    scene.lights.push_back(down);
    return scene;
}

}  // namespace

TEST(FillLights, BlockedFillLightShadowsTheDiscUnderTheSphere) {
    const Scene scene = sphereAbovePlaneWithFill();
    const Framebuffer lit = renderScene(scene, /*shadows=*/false);
    const Framebuffer shadowed = renderScene(scene, /*shadows=*/true);
    const RayCamera camera(scene.camera, scene.image.width, scene.image.height);
    const float blue = scene.objects[0].material.diffuseColor.b;
    int inside = 0, judged = 0;
    for (int y = 0; y < lit.height; ++y) {
        for (int x = 0; x < lit.width; ++x) {
            const PixelRecord& r = shadowed.records[shadowed.index(x, y)];
            if (r.object != 0) continue;
            const double distance = glm::length(planePoint(camera, lit, x, y));
            if (std::fabs(distance - 0.5) < 0.02) continue;  // the polygonal sphere's rim
            ++judged;
            const bool predicted = distance < 0.5;
            inside += predicted;
            EXPECT_EQ(r.shadowed, predicted) << "pixel " << x << ", " << y;
            // The fill light's term is gone exactly where it is blocked; the key light's colour stays.
            const float removed = (glm::vec3(lit.color[lit.index(x, y)]) - glm::vec3(shadowed.color[shadowed.index(x, y)])).b;
            EXPECT_NEAR(removed, predicted ? blue : 0.0f, 1e-6f) << "pixel " << x << ", " << y;
            EXPECT_EQ(lit.color[lit.index(x, y)].r, shadowed.color[shadowed.index(x, y)].r);
        }
    }
    EXPECT_GT(inside, 200);
    EXPECT_GT(judged, 20000);
}

TEST(FillLights, ImagesAreByteIdenticalForAnyThreadCount) {
    Scene scene = sphereAbovePlaneWithFill();
    scene.keyLight().shadows.reset();  // every light casts shadows
    scene.image.samples = 2;
    scene.lights.push_back(sideLight());
    Light spot;
    spot.type = LightType::Spot;
    spot.position = glm::vec3(1, 3, 1);
    spot.direction = glm::vec3(-1, -3, -1);
    spot.color = glm::vec3(1.0f, 0.5f, 0.0f);
    scene.lights.push_back(spot);
    const Framebuffer one = renderScene(scene, true, 1);
    for (int threads : {2, 3, 8}) {
        const Framebuffer many = renderScene(scene, true, threads);
        ASSERT_EQ(one.color.size(), many.color.size());
        EXPECT_EQ(0, std::memcmp(one.color.data(), many.color.data(), one.color.size() * sizeof(glm::vec4))) << threads << " threads";
    }
}
