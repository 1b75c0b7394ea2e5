// Lines in mirrors and through glass (LineStyle::inReflections, reflected_lines.hpp): a sphere's
// outline seen in a flat mirror holds the asked width in the image (its ink over its length, as
// line_styling_test measures), as the mirrored sphere's own outline does; seen through a tilted
// glass slab the refracted outline has the asked width times the glass's transmitted share; a
// 0.4 mirror shows the reflected ink at 0.4; the line passes (line, line.outline) carry the
// reflected lines at that weight; inReflections false draws none of them, an object's own block
// deciding for its own lines; any thread count gives the same bytes.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include "tests/tracer/line_scenes.hpp"
#include "tracer/embree/kernel/secondary_rays.hpp"
#include <celray/aovs.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kWidth = 3.0f;

// A unit sphere 1.5 above a wide floor (a mirror of `mirror`), seen from the front and above so
// that its reflection lies clear of it below. Outlines only, 3 px.
Scene sphereOverMirror(float mirror) {
    Scene scene = lineScene({makeGroundPlane(30.0f, 0.0f, 4), makeSphere(glm::vec3(0.0f, 1.5f, 0.0f), 1.0f, 96, 48)}, 320, 320,
                            glm::vec3(0.0f, 2.0f, 9.0f), kWidth);
    scene.camera.fovy = 45.0f;
    scene.objects[0].material.mirror = mirror;
    scene.lines.kinds = kLineOutline;
    scene.lines.minLength = 0.0f;
    return scene;
}

// The same world as the mirror shows it: the sphere mirrored below y = 0, no floor.
Scene mirroredSphereAlone() {
    Scene scene = sphereOverMirror(0.0f);
    scene.objects.erase(scene.objects.begin());
    scene.objects[0].mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f, -1.5f, 0.0f), 1.0f, 96, 48));
    return scene;
}

double sumStrength(const Framebuffer& fb) {
    double ink = 0.0;
    for (const float s : fb.lineStrength) ink += s;
    return ink;
}

// The circumference of the disc the pixels showing `object` cover.
double discCircumference(const Framebuffer& fb, std::uint32_t object) {
    int area = 0;
    for (const PixelRecord& r : fb.records) area += r.object == object;
    return 2.0 * kPi * std::sqrt(area / kPi);
}

bool sameBytes(const Framebuffer& a, const Framebuffer& b) {
    return a.color.size() == b.color.size() && std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
           a.lineStrength == b.lineStrength && a.lineKind == b.lineKind;
}

// Orthographic rays down -z onto a sphere behind a glass slab turned by 30 degrees about y (its
// faces two planes, the normals outward); outlines only. Parallel faces shift what lies behind
// and magnify nothing: the refracted outline is as long as the plain one.
Scene sphereBehindGlass(bool slab, bool inReflections) {
    Scene scene = lineScene({makeSphere(glm::vec3(0.0f, 0.0f, -4.0f), 1.2f, 96, 48)}, 240, 240, glm::vec3(0.0f, 0.0f, 10.0f), kWidth);
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 4.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 40.0f;
    scene.lines.kinds = kLineOutline;
    scene.lines.minLength = 0.0f;
    scene.lines.inReflections = inReflections;
    if (!slab) return scene;
    const float tilt = float(30.0 * kPi / 180.0);
    const glm::vec3 normal(std::sin(tilt), 0.0f, std::cos(tilt));
    for (const float side : {1.0f, -1.0f}) {
        SceneObject face;
        face.mesh = std::make_shared<TriangleMesh>(makeGroundPlane(20.0f, 0.0f, 2));
        glm::mat4 m = glm::translate(glm::mat4(1.0f), normal * (0.5f * side));
        m = glm::rotate(m, tilt, glm::vec3(0, 1, 0));
        m = glm::rotate(m, float((side > 0 ? 90.0 : -90.0) * kPi / 180.0), glm::vec3(1, 0, 0));
        face.model = m;
        face.material.glass.enabled = true;
        face.material.glass.ior = 1.5f;
        scene.objects.push_back(face);
    }
    return scene;
}

}  // namespace

TEST(ReflectedLines, AFlatMirrorsReflectedOutlineHoldsTheAskedWidth) {
    Scene off = sphereOverMirror(1.0f);
    off.lines.inReflections = false;
    const Framebuffer withReflections = renderLines(sphereOverMirror(1.0f), 1);
    const Framebuffer without = renderLines(off, 1);
    const Framebuffer alone = renderLines(mirroredSphereAlone(), 1);
    // The reflected outline's ink: what the mirror's lines add (the sphere's own outline and the
    // floor's far edge are in both).
    const double ink = sumStrength(withReflections) - sumStrength(without);
    const double length = discCircumference(alone, 0);
    ASSERT_GT(length, 200.0);
    EXPECT_NEAR(ink / length, kWidth, 0.5);
    // As wide as the mirrored sphere's own outline seen directly.
    EXPECT_NEAR(ink / length, sumStrength(alone) / length, 0.25);
    // And it lies where that outline does: pixels of ink in one and none in the other are few.
    int both = 0, onlyOne = 0;
    for (std::size_t k = 0; k < alone.lineStrength.size(); ++k) {
        const float reflected = withReflections.lineStrength[k] - without.lineStrength[k];
        const bool a = reflected > 0.5f, b = alone.lineStrength[k] > 0.5f;
        both += a && b;
        onlyOne += a != b;
    }
    EXPECT_GT(both, 400);
    EXPECT_LT(onlyOne, both / 20);
}

TEST(ReflectedLines, InkIsWeightedByTheMirrorsShareAndTheLinePassesCarryIt) {
    Scene off = sphereOverMirror(0.4f);
    off.lines.inReflections = false;
    const double full = sumStrength(renderLines(sphereOverMirror(1.0f), 1)) - sumStrength(renderLines(sphereOverMirror(0.0f), 1));
    const double partial = sumStrength(renderLines(sphereOverMirror(0.4f), 1)) - sumStrength(renderLines(off, 1));
    EXPECT_GT(full, 500.0);
    EXPECT_NEAR(partial / full, 0.4, 0.01);
    // The line passes: "line" and "line.outline" hold the reflected outline at 0.4 too.
    Scene scene = sphereOverMirror(0.4f);
    scene.image.aovs = {"line", "line.outline"};
    off.image.aovs = scene.image.aovs;
    const AovRender on = renderWithAovs(scene, TraceScene(scene));
    const AovRender none = renderWithAovs(off, TraceScene(off));
    for (const char* pass : {"line", "line.outline"}) {
        const std::vector<float>* a = on.passes.find(pass);
        const std::vector<float>* b = none.passes.find(pass);
        ASSERT_NE(a, nullptr);
        ASSERT_NE(b, nullptr);
        double added = 0.0;
        float strongest = 0.0f;
        for (std::size_t k = 0; k < a->size(); ++k) {
            added += double((*a)[k]) - double((*b)[k]);
            if ((*b)[k] == 0.0f) strongest = std::max(strongest, (*a)[k]);
        }
        EXPECT_NEAR(added / full, 0.4, 0.01) << pass;  // half floats: well within the tolerance
        EXPECT_NEAR(strongest, 0.4f, 2e-3f) << pass;   // no reflected pixel darker than the mirror's share
    }
}

TEST(ReflectedLines, ThroughAGlassSlabTheRefractedOutlineHasTheAskedWidth) {
    const Framebuffer plain = renderLines(sphereBehindGlass(false, true), 1);
    const Framebuffer withLines = renderLines(sphereBehindGlass(true, true), 1);
    const Framebuffer without = renderLines(sphereBehindGlass(true, false), 1);
    const double length = discCircumference(plain, 0);
    ASSERT_GT(length, 300.0);
    EXPECT_NEAR(sumStrength(plain) / length, kWidth, 0.5);
    // Through the slab: twice the transmitted share of the Fresnel reflectance at 30 degrees.
    glm::vec3 in(0.0f), out(0.0f);
    const float tilt = float(30.0 * kPi / 180.0);
    const glm::vec3 n(std::sin(tilt), 0.0f, std::cos(tilt));
    const float first = refractRay(glm::vec3(0, 0, -1), n, 1.0f / 1.5f, in);
    const float second = refractRay(in, n, 1.5f, out);
    const double share = double((1.0f - first) * (1.0f - second));
    const double ink = sumStrength(withLines) - sumStrength(without);
    EXPECT_NEAR(ink / length / share, kWidth, 0.5);
    EXPECT_EQ(sumStrength(without), 0.0);  // the slab's own edges lie outside the image
}

TEST(ReflectedLines, InReflectionsFalseDrawsNoneOfThemAndThreadsAgree) {
    // Off, the mirror shows the reflected sphere with no line around it: no ink below the sphere.
    Scene off = sphereOverMirror(1.0f);
    off.lines.inReflections = false;
    const Framebuffer without = renderLines(off, 1);
    const Framebuffer alone = renderLines(mirroredSphereAlone(), 1);
    int inkWhereTheReflectionIs = 0;
    for (std::size_t k = 0; k < alone.lineStrength.size(); ++k) inkWhereTheReflectionIs += alone.lineStrength[k] > 0.0f && without.lineStrength[k] > 0.0f;
    EXPECT_EQ(inkWhereTheReflectionIs, 0);
    // An object's own block decides for its own lines: the sphere's false is the scene's false here
    // (the sphere is all the mirror shows), and the scene's false with the sphere's true draws them.
    Scene sphereOff = sphereOverMirror(1.0f);
    sphereOff.objects[1].lines = sphereOff.lines;
    sphereOff.objects[1].lines->inReflections = false;
    EXPECT_TRUE(sameBytes(without, renderLines(sphereOff, 1)));
    Scene sphereOn = off;
    sphereOn.objects[1].lines = sphereOverMirror(1.0f).lines;
    EXPECT_TRUE(sameBytes(renderLines(sphereOverMirror(1.0f), 1), renderLines(sphereOn, 1)));
    // A mirror of 0 is no mirror: its lines are the plain scene's, bit for bit, either way.
    Scene plain = sphereOverMirror(0.0f);
    Scene plainOff = plain;
    plainOff.lines.inReflections = false;
    EXPECT_TRUE(sameBytes(renderLines(plain, 1), renderLines(plainOff, 1)));
    // Any thread count: the same bytes, with mirrors, glass and lines in both.
    Scene scene = sphereOverMirror(0.7f);
    SceneObject glass;
    glass.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(2.0f, 1.0f, 1.5f), 0.8f, 48, 24));
    glass.material.glass.enabled = true;
    scene.objects.push_back(glass);
    const Framebuffer one = renderLines(scene, 1);
    EXPECT_TRUE(sameBytes(one, renderLines(scene, 2)));
    EXPECT_TRUE(sameBytes(one, renderLines(scene, 7)));
}
