// The framing rule (<celray/framing.hpp>) against geometry whose answer is known: every vertex is
// projected with the camera's own view() and projection(), as both back ends do, and the fill,
// the centring and the direction are checked against the documented numbers.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include "toon/scene/principal_axes.hpp"
#include "toon/scene/view_names.hpp"
#include <celray/framing.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// An axis-aligned box centred on the origin, wound outward.
TriangleMesh makeBox(const glm::vec3& size) {
    MeshArrays arrays;
    for (int i = 0; i < 8; ++i)
        arrays.positions.push_back(0.5f * size * glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    const unsigned faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        arrays.triangles.push_back({f[0], f[1], f[2]});
        arrays.triangles.push_back({f[0], f[2], f[3]});
    }
    return *meshFromArrays(std::move(arrays), "box").mesh;
}

Scene sceneOf(const TriangleMesh& mesh, int width, int height, const glm::mat4& model = glm::mat4(1.0f)) {
    Scene scene = sceneWithMesh(mesh, width, height);
    scene.objects[0].model = model;
    return scene;
}

// NDC bounds of every vertex of the scene.
struct Bounds {
    glm::vec2 lo{INFINITY}, hi{-INFINITY};
    float depthLo = INFINITY, depthHi = -INFINITY;  // view-space distance along the view
};

Bounds projected(const Scene& scene) {
    const glm::mat4 view = scene.camera.view(), projection = scene.camera.projection(scene.image.width, scene.image.height);
    Bounds b;
    for (const SceneObject& object : scene.objects) {
        for (const glm::vec3& p : object.mesh->positions) {
            const glm::vec4 eye = view * object.model * glm::vec4(p, 1.0f);
            const glm::vec4 clip = projection * eye;
            const glm::vec2 ndc = glm::vec2(clip) / clip.w;
            b.lo = glm::min(b.lo, ndc), b.hi = glm::max(b.hi, ndc);
            b.depthLo = std::min(b.depthLo, -eye.z), b.depthHi = std::max(b.depthHi, -eye.z);
        }
    }
    return b;
}

// The binding axis (0: across, 1: up the image; -1: whichever spans more) spans 85 % of its
// half-extent on both sides, the other at most that; both are centred; near and far enclose every
// vertex.
void expectFramed(const Scene& scene, int bindingAxis) {
    const Bounds b = projected(scene);
    if (bindingAxis < 0) bindingAxis = b.hi.x - b.lo.x >= b.hi.y - b.lo.y ? 0 : 1;
    const int other = 1 - bindingAxis;
    EXPECT_NEAR(b.hi[bindingAxis], 0.85f, 0.02f);
    EXPECT_NEAR(b.lo[bindingAxis], -0.85f, 0.02f);
    EXPECT_LE(b.hi[other], 0.85f + 0.02f);
    EXPECT_NEAR(b.hi[other] + b.lo[other], 0.0f, 0.01f) << "centred across the other axis";
    EXPECT_GT(b.hi[other], 0.05f) << "not collapsed";
    EXPECT_LT(scene.camera.near, b.depthLo);
    EXPECT_GT(scene.camera.far, b.depthHi);
    EXPECT_GT(scene.camera.near, 0.0f);
}

glm::vec3 viewDirection(const Scene& scene) { return glm::normalize(scene.camera.eye - scene.camera.target); }

}  // namespace

TEST(Framing, SymmetricEigenSolvesRandomMatrices) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    for (int trial = 0; trial < 50; ++trial) {
        glm::dmat3 m;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r <= c; ++r) m[c][r] = m[r][c] = value(random);
        const SymmetricEigen e = symmetricEigen(m);
        for (int i = 0; i < 3; ++i) {
            const glm::dvec3 v = e.vectors[i];
            EXPECT_NEAR(glm::length(m * v - e.values[i] * v), 0.0, 1e-9);
            for (int j = 0; j < 3; ++j) EXPECT_NEAR(glm::dot(v, glm::dvec3(e.vectors[j])), i == j ? 1.0 : 0.0, 1e-12);
        }
    }
}

TEST(Framing, LongBoxLiesAcrossTheImageAndFillsEightyFivePercentOfIt) {
    Scene scene = sceneOf(makeBox({10, 1, 1}), 1280, 720);
    frameScene(scene);
    expectFramed(scene, 0);  // the long side binds, across the image
    const Bounds b = projected(scene);
    const float widthPixels = (b.hi.x - b.lo.x) * 1280, heightPixels = (b.hi.y - b.lo.y) * 720;
    EXPECT_GT(widthPixels, 2.0f * heightPixels);
}

TEST(Framing, RoundModelBindsOnTheNarrowerSideOfLandscapeAndPortrait) {
    const TriangleMesh sphere = makeSphere(glm::vec3(1, 2, 3), 2.0f, 48, 24);
    Scene landscape = sceneOf(sphere, 1280, 720), portrait = sceneOf(sphere, 600, 1000);
    frameScene(landscape);
    frameScene(portrait);
    expectFramed(landscape, 1);
    expectFramed(portrait, 0);
}

TEST(Framing, LongBoxInAPortraitImageBindsAcross) {
    Scene scene = sceneOf(makeBox({10, 1, 1}), 500, 1000);
    frameScene(scene);
    expectFramed(scene, 0);
}

TEST(Framing, ThreeQuarterViewOfFileAxesForAShapeWithoutPreferredAxes) {
    // A sphere's variances are equal: the axes are the file's, so the direction is the rule's own.
    Scene scene = sceneOf(makeSphere(glm::vec3(0), 1.0f, 32, 16), 640, 480);
    frameScene(scene);
    const float turn = glm::radians(35.0f), raise = glm::radians(25.0f);
    const glm::vec3 expected(std::cos(raise) * std::sin(turn), std::sin(raise), std::cos(raise) * std::cos(turn));
    EXPECT_NEAR(glm::distance(viewDirection(scene), expected), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::distance(scene.camera.up, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
}

TEST(Framing, AMeshTurnedAboutUpGetsTheSameFramingRelativeToItsShape) {
    // Distinct extents, so every principal axis is defined: turned about the up axis, the model
    // takes its camera with it (the principal axes choose the front).
    const TriangleMesh box = makeBox({4, 2, 1});
    Scene plain = sceneOf(box, 800, 600);
    const glm::mat4 rotation = glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::vec3(0, 1, 0));
    Scene turned = sceneOf(box, 800, 600, rotation);
    frameScene(plain);
    frameScene(turned);
    const glm::mat3 r(rotation);
    const float distance = glm::distance(plain.camera.eye, plain.camera.target);
    EXPECT_NEAR(glm::distance(turned.camera.eye, r * plain.camera.eye), 0.0f, 1e-3f * distance);
    EXPECT_NEAR(glm::distance(turned.camera.target, r * plain.camera.target), 0.0f, 1e-3f * distance);
    EXPECT_NEAR(glm::distance(turned.camera.up, r * plain.camera.up), 0.0f, 1e-4f);
    expectFramed(turned, 0);
}

TEST(Framing, ALeaningMeshIsNotShownRolled) {
    // Tilted 30 degrees off the file's up: the picture's up stays +Y (no roll), and the front is the
    // principal front turned level, so the view still comes from the model's front three-quarter.
    const TriangleMesh box = makeBox({4, 2, 1});
    const glm::mat4 tilt = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(1, 0, 0));
    Scene scene = sceneOf(box, 800, 600, tilt);
    frameScene(scene);
    EXPECT_NEAR(glm::distance(scene.camera.up, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
    const glm::vec3 view = viewDirection(scene);
    EXPECT_GT(view.y, 0.3f) << "raised above the model";
    EXPECT_GT(view.z, 0.5f) << "from the front";
    expectFramed(scene, 0);
}

TEST(Framing, ZUpModelGetsAPrincipalUpAndStandsUprightWhenToldItsUp) {
    // A tall slab, modelled Y-up (1 x 3 x 0.5), and the same slab as a Z-up file has it: turned
    // +90 degrees about X (y -> z, z -> -y).
    const glm::mat4 toZUp = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0));
    Scene yUp = sceneOf(makeBox({1, 3, 0.5f}), 720, 720);
    Scene zUp = sceneOf(makeBox({1, 3, 0.5f}), 720, 720, toZUp);
    frameScene(yUp);
    frameScene(zUp);
    // By default the file is taken as Y-up: up is still a principal axis of the model (its y, the
    // slab's thickness), never tilted, and the view is 25 degrees off it, so the framing is sound.
    EXPECT_NEAR(glm::distance(zUp.camera.up, glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::dot(viewDirection(zUp), glm::vec3(0, 1, 0)), std::sin(glm::radians(25.0f)), 1e-4f);
    expectFramed(zUp, -1);
    // Told the file is Z-up, the slab stands upright: exactly the Y-up model's framing, turned.
    FramingOptions options;
    options.up = glm::vec3(0, 0, 1);
    frameScene(zUp, options);
    const glm::mat3 r(toZUp);
    const float distance = glm::distance(yUp.camera.eye, yUp.camera.target);
    EXPECT_NEAR(glm::distance(zUp.camera.eye, r * yUp.camera.eye), 0.0f, 1e-3f * distance);
    EXPECT_NEAR(glm::distance(zUp.camera.up, glm::vec3(0, 0, 1)), 0.0f, 1e-5f);
    const Bounds b = projected(zUp);
    EXPECT_GT(b.hi.y - b.lo.y, 2.0f * (b.hi.x - b.lo.x)) << "taller than wide in the image";
}

TEST(Framing, EachViewLooksFromItsSide) {
    const TriangleMesh box = makeBox({3, 2, 1});
    // 3 x 2 x 1 at 16:9: seen from the front, back or a side the height binds (2 against 3 / 1.78
    // or 1 / 1.78); from the top the 3 binds across.
    const struct {
        View view;
        glm::vec3 direction;
        int binding;
    } cases[] = {{View::Front, {0, 0, 1}, 1}, {View::Back, {0, 0, -1}, 1}, {View::Left, {-1, 0, 0}, 1},
                 {View::Right, {1, 0, 0}, 1}, {View::Top, {0, 1, 0}, 0}};
    for (const auto& c : cases) {
        SCOPED_TRACE(viewName(c.view));
        Scene scene = sceneOf(box, 640, 360);
        frameScene(scene, c.view);
        EXPECT_NEAR(glm::distance(viewDirection(scene), c.direction), 0.0f, 1e-5f);
        expectFramed(scene, c.binding);
    }
    // The plan view keeps the front at the bottom of the image.
    Scene top = sceneOf(box, 640, 360);
    frameScene(top, View::Top);
    EXPECT_NEAR(glm::distance(top.camera.up, glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
}

TEST(Framing, ViewNamesParseAndRoundTrip) {
    for (View view : {View::Front, View::Back, View::Left, View::Right, View::Top, View::ThreeQuarter}) {
        View parsed = View::Front;
        ASSERT_TRUE(parseView(viewName(view), parsed));
        EXPECT_EQ(parsed, view);
        EXPECT_NE(viewNames().find(viewName(view)), std::string::npos);
    }
    View parsed;
    EXPECT_FALSE(parseView("side", parsed));
}

TEST(Framing, SeveralObjectsAreFramedTogetherInWorldSpace) {
    Scene scene = sceneOf(makeSphere(glm::vec3(0), 1.0f, 24, 12), 1280, 720);
    SceneObject second = scene.objects[0];
    second.model = glm::translate(glm::mat4(1.0f), glm::vec3(6, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    scene.objects.push_back(second);
    frameScene(scene, View::Front);
    expectFramed(scene, 0);  // the pair is wide: it binds across
}

TEST(Framing, ModelFarFromTheOriginIsFramedAsNearIt) {
    const TriangleMesh box = makeBox({4, 2, 1});
    Scene near = sceneOf(box, 800, 600);
    Scene far = sceneOf(box, 800, 600, glm::translate(glm::mat4(1.0f), glm::vec3(1e5f, -2e5f, 3e5f)));
    frameScene(near);
    frameScene(far);
    EXPECT_NEAR(glm::distance(far.camera.eye - glm::vec3(1e5f, -2e5f, 3e5f), near.camera.eye), 0.0f, 0.05f);
    expectFramed(far, 0);
}

TEST(Framing, LightSitsBehindTheEyeUpperRight) {
    Scene scene = sceneOf(makeBox({2, 2, 2}), 640, 480);
    frameScene(scene);
    placeLightBehindEye(scene);
    const glm::vec3 light = glm::vec3(scene.camera.view() * scene.keyLight().seedPosition());
    const glm::vec3 direction = glm::normalize(light);
    EXPECT_NEAR(glm::distance(direction, glm::normalize(glm::vec3(0.4f, 0.5f, 0.77f))), 0.0f, 1e-4f);
    EXPECT_EQ(scene.keyLight().seedPosition().w, 1.0f);
}
