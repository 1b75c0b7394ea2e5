// Styles per object and per material (issue 23 item 4): each object's and each material's own
// line width, colour, kinds and on/off measured on the line planes, the rule on a boundary
// between two styles, and toon models of their own shading only their surfaces, in any mix
// inside one packet, bit for bit as a packet of one look.
#include <cmath>

#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_validation.hpp>
#include "tests/support/test_support.hpp"
#include "tests/tracer/line_scenes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Ink {
    double strength = 0.0;  // the line strength summed
    int objectPixels = 0;
    int solid = 0;  // pixels the line covers fully
    glm::dvec3 solidColor{0.0};  // their mean colour
};

// The lines in the pixels where `inside` holds.
template <class Inside>
Ink inkWhere(const Framebuffer& fb, Inside inside) {
    Ink ink;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            if (!inside(x, y)) continue;
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            ink.strength += fb.lineStrength[k];
            ink.objectPixels += fb.records[k].object != kNoHit;
            if (fb.lineStrength[k] >= 0.999f) {
                ++ink.solid;
                ink.solidColor += glm::dvec3(fb.at(x, y));
            }
        }
    if (ink.solid) ink.solidColor /= double(ink.solid);
    return ink;
}

// An outline's width as its ink over the circumference of the disc the pixels cover.
double discOutlineWidth(const Ink& ink) { return ink.strength / (2.0 * kPi * std::sqrt(ink.objectPixels / kPi)); }

// Two unit spheres side by side at one distance (object 0 left, object 1 right), outlines only.
Scene twoSpheres() {
    Scene scene = lineScene({makeSphere(glm::vec3(-1.6f, 0.0f, 0.0f), 1.0f, 96, 48), makeSphere(glm::vec3(1.6f, 0.0f, 0.0f), 1.0f, 96, 48)}, 480,
                            240, glm::vec3(0.0f, 0.0f, 8.0f), 2.0f);
    scene.lines.kinds = kLineOutline;
    return scene;
}

bool leftHalf(int x) { return x < 240; }

// A sphere whose triangles right of x = 0 use material slot 1, the others slot 0.
SceneObject twoSlotSphere() {
    SceneObject object;
    TriangleMesh mesh = makeSphere(glm::vec3(0.0f), 1.0f, 96, 48);
    mesh.materialSlots.resize(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        mesh.materialSlots[t] = mesh.positions[tri[0]].x + mesh.positions[tri[1]].x + mesh.positions[tri[2]].x > 0.0f ? 1u : 0u;
    }
    object.mesh = std::make_shared<TriangleMesh>(mesh);
    object.materials = {Material{}, Material{}};
    object.material = object.materials[0];
    return object;
}

// That sphere alone, 240 pixels square, seen from 4.5 in front, lines of the given width.
Scene twoSlotSphereScene(float lineWidth) {
    Scene scene = lineScene({}, 240, 240, glm::vec3(0.0f, 0.0f, 4.5f), lineWidth);
    scene.objects.push_back(twoSlotSphere());
    return scene;
}

}  // namespace

TEST(StyleOverrides, TwoObjectsDrawTheirOwnWidthsColoursAndKinds) {
    Scene scene = twoSpheres();
    LineStyle wide = scene.lines;
    wide.width = 6.0f;
    wide.color = glm::vec3(0.0f, 0.0f, 1.0f);
    scene.objects[1].lines = wide;
    scene.lines.color = glm::vec3(1.0f, 0.0f, 0.0f);  // object 0's: the scene's
    scene.objects[0].lines = scene.lines;
    validateScene(scene);
    const Framebuffer fb = renderLines(scene);
    const Ink left = inkWhere(fb, [](int x, int) { return leftHalf(x); });
    const Ink right = inkWhere(fb, [](int x, int) { return !leftHalf(x); });
    EXPECT_NEAR(discOutlineWidth(left), 2.0, 0.25);
    EXPECT_NEAR(discOutlineWidth(right), 6.0, 0.5);
    ASSERT_GT(left.solid, 50);
    ASSERT_GT(right.solid, 200);
    EXPECT_NEAR(left.solidColor.r, 1.0, 1e-3);
    EXPECT_NEAR(left.solidColor.b, 0.0, 1e-3);
    EXPECT_NEAR(right.solidColor.b, 1.0, 1e-3);
    EXPECT_NEAR(right.solidColor.r, 0.0, 1e-3);

    // Kinds: the right sphere draws creases only (a smooth sphere has none) and so no outline;
    // the left one keeps its outline.
    scene.objects[1].lines->kinds = kLineCrease;
    const Framebuffer kinds = renderLines(scene);
    EXPECT_NEAR(discOutlineWidth(inkWhere(kinds, [](int x, int) { return leftHalf(x); })), 2.0, 0.25);
    EXPECT_LT(inkWhere(kinds, [](int x, int) { return !leftHalf(x); }).strength, 1.0);

    // Off: an object whose lines are off has none.
    scene.objects[1].lines->kinds = kLineOutline;
    scene.objects[0].lines->enabled = false;
    const Framebuffer off = renderLines(scene);
    EXPECT_LT(inkWhere(off, [](int x, int) { return leftHalf(x); }).strength, 1.0);
    EXPECT_NEAR(discOutlineWidth(inkWhere(off, [](int x, int) { return !leftHalf(x); })), 6.0, 0.5);
}

TEST(StyleOverrides, AMaterialsOwnLinesDrawItsSlotsOutline) {
    Scene scene = twoSlotSphereScene(2.0f);
    scene.lines.kinds = kLineOutline;
    LineStyle red = scene.lines;
    red.color = glm::vec3(1.0f, 0.0f, 0.0f);
    red.width = 5.0f;
    scene.objects[0].materials[1].lines = red;
    validateScene(scene);
    const Framebuffer fb = renderLines(scene);
    // Away from the seam (x = 0 on the sphere, the image's middle column).
    auto leftSide = [](int x, int) { return x < 110; };
    auto rightSide = [](int x, int) { return x >= 130; };
    const Ink left = inkWhere(fb, leftSide), right = inkWhere(fb, rightSide);
    ASSERT_GT(left.solid, 20);
    ASSERT_GT(right.solid, 100);
    EXPECT_LT(glm::length(left.solidColor), 1e-3);  // the scene's black
    EXPECT_NEAR(right.solidColor.r, 1.0, 1e-3);
    EXPECT_NEAR(right.solidColor.g, 0.0, 1e-3);
    // Each side's ink per unit of outline: the material's width on its side, the scene's on the other.
    EXPECT_NEAR(right.strength / left.strength, 2.5, 0.3);
    // No material line where the slots meet: neither style draws that kind.
    EXPECT_EQ(countKind(fb, kLineMaterial), 0);

    // The material's lines off: its side has none, the other keeps its own.
    scene.objects[0].materials[1].lines->enabled = false;
    const Framebuffer off = renderLines(scene);
    EXPECT_LT(inkWhere(off, rightSide).strength, 1.0);
    EXPECT_NEAR(inkWhere(off, leftSide).strength, left.strength, 1e-6 * left.strength);
}

TEST(StyleOverrides, AMaterialLineBetweenTwoStylesIsTheLowerSlotsUnlessTheOtherHasPriority) {
    Scene scene = twoSlotSphereScene(3.0f);
    scene.lines.kinds = kLineMaterial;
    LineStyle blue = scene.lines;
    blue.color = glm::vec3(0.0f, 0.0f, 1.0f);
    scene.objects[0].materials[1].lines = blue;
    LineStyle green = scene.lines;
    green.color = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.objects[0].materials[0].lines = green;
    validateScene(scene);
    auto seam = [](int x, int) { return x >= 100 && x < 140; };
    const Ink lower = inkWhere(renderLines(scene), seam);
    ASSERT_GT(lower.solid, 100);
    EXPECT_NEAR(lower.solidColor.g, 1.0, 1e-3);  // slot 0's, along the whole seam
    scene.objects[0].materials[1].lines->priority = 1;
    const Ink priority = inkWhere(renderLines(scene), seam);
    ASSERT_GT(priority.solid, 100);
    EXPECT_NEAR(priority.solidColor.b, 1.0, 1e-3);
}

TEST(StyleOverrides, StylesPerMaterialAreTheSameForAnyThreadCount) {
    Scene scene = twoSlotSphereScene(3.0f);
    scene.lines.kinds = kLineAllKinds;
    LineStyle blue = scene.lines;
    blue.color = glm::vec3(0.0f, 0.0f, 1.0f);
    blue.taper = 10.0f;
    scene.objects[0].materials[1].lines = blue;
    const Framebuffer one = renderLines(scene, 1), many = renderLines(scene, 0);
    EXPECT_EQ(one.lineStrength, many.lineStrength);
    EXPECT_EQ(one.color, many.color);
}

namespace {

// The cel preset on two spheres; object 1 gets a toon model of its own.
Scene celSpheres() {
    Scene scene = twoSpheres();
    scene.toon = presetByName("cel");
    scene.lines.enabled = false;  // the shading alone
    return scene;
}

int differing(const Framebuffer& a, const Framebuffer& b, bool left) {
    int n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) n += leftHalf(x) == left && a.at(x, y) != b.at(x, y);
    return n;
}

}  // namespace

TEST(StyleOverrides, AnObjectsOwnToonModelShadesOnlyItsSurface) {
    Scene scene = celSpheres();
    const Framebuffer plain = renderScene(scene);
    ToonModel own = *scene.toon.model;
    own.bands = {ToonModelBand{0.0f, true, glm::vec3(0.1f, 0.1f, 0.4f), 1.0f}, ToonModelBand{0.5f, true, glm::vec3(0.9f, 0.9f, 0.2f), 1.0f}};
    own.rim.enabled = false;  // and no highlight or shadow colour: the bands alone
    own.highlight.enabled = false;
    own.shadowMode = ShadowColorMode::None;
    own.softness = 0.0f;  // hard band edges
    scene.objects[1].toon = own;
    validateScene(scene);
    const Framebuffer styled = renderScene(scene);
    EXPECT_EQ(differing(plain, styled, true), 0);
    EXPECT_GT(differing(plain, styled, false), 3000);
    // The right sphere shows exactly its two band colours.
    for (int y = 0; y < styled.height; ++y)
        for (int x = 240; x < styled.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(styled.width) + std::size_t(x);
            if (styled.records[k].object != 1) continue;
            const glm::vec4 c = styled.at(x, y);
            const bool dark = glm::length(glm::vec3(c) - glm::vec3(0.1f, 0.1f, 0.4f)) < 1e-6f;
            const bool lit = glm::length(glm::vec3(c) - glm::vec3(0.9f, 0.9f, 0.2f)) < 1e-6f;
            ASSERT_TRUE(dark || lit) << x << "," << y << ": " << c.r << " " << c.g << " " << c.b;
        }
    // The same view with the model as the whole scene's: the right sphere is that render's, pixel for pixel.
    Scene whole = celSpheres();
    whole.toon.model = own;
    EXPECT_EQ(differing(renderScene(whole), styled, false), 0);
}

TEST(StyleOverrides, AMaterialsOwnToonModelOverridesItsObjectsInMixedPackets) {
    Scene scene = twoSlotSphereScene(2.0f);
    scene.toon = presetByName("cel");
    scene.lines.enabled = false;
    const Framebuffer plain = renderScene(scene);
    // An override equal to the scene's model changes nothing: the look path is the plain path.
    scene.objects[0].toon = *scene.toon.model;
    const Framebuffer same = renderScene(scene);
    EXPECT_EQ(plain.color, same.color);
    ToonModel soft = *presetByName("soft").model;
    scene.objects[0].materials[1].toon = soft;
    validateScene(scene);
    const Framebuffer mixed = renderScene(scene, false, 1);
    EXPECT_EQ(mixed.color, renderScene(scene, false, 0).color);
    int changedLeft = 0, changedRight = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 240; ++x) {
            const bool differs = plain.at(x, y) != mixed.at(x, y);
            changedLeft += differs && x < 112;  // away from the seam's triangles, up to 5 pixels wide
            changedRight += differs && x >= 128;
        }
    EXPECT_EQ(changedLeft, 0);
    EXPECT_GT(changedRight, 2000);
    // Slot 1's pixels are those of the sphere rendered with `soft` throughout.
    Scene softScene = scene;
    softScene.objects[0].toon = soft;
    softScene.objects[0].materials[1].toon.reset();
    const Framebuffer allSoft = renderScene(softScene);
    int unequal = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 128; x < 240; ++x) unequal += allSoft.at(x, y) != mixed.at(x, y);
    EXPECT_EQ(unequal, 0);
}

TEST(StyleOverrides, AToonOverrideNeedsTheGeneralModel) {
    Scene scene = twoSpheres();  // the seed preset
    scene.objects[1].toon = *presetByName("cel").model;
    try {
        validateScene(scene);
        FAIL() << "a toon override under seed was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "line test: objects[1].toon: a toon override needs a preset with the general toon model (cel, soft); "
                                         "this scene's is \"seed\"");
    }
    scene.toon = presetByName("cel");
    scene.objects[1].materials = {Material{}};
    scene.objects[1].materials[0].toon = *scene.toon.model;
    scene.objects[1].materials[0].toon->bands.clear();
    EXPECT_THROW(validateScene(scene), Error);
}
