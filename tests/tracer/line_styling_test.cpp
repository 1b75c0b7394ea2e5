// Styled strokes: the width by depth (near/far widths, Pencil+'s reduction) and the taper at a
// stroke's free ends, measured on the line-strength plane; the chain step they read
// (line_strokes.hpp) on segments made by hand.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tests/tracer/line_scenes.hpp"
#include "tracer/embree/lines/line_strokes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A sphere's outline width measured as its ink over its length: the line strength summed over the
// image half the sphere lies in, over the circumference of the disc its pixels cover.
double outlineWidth(const Framebuffer& fb, bool leftHalf) {
    double ink = 0.0;
    int area = 0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            if ((x < fb.width / 2) != leftHalf) continue;
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            ink += fb.lineStrength[k];
            area += fb.records[k].object != kNoHit;
        }
    return ink / (2.0 * kPi * std::sqrt(area / kPi));
}

// Two spheres of radius 1 side by side, the left one 6 from the eye, the right one 14.
Scene nearAndFarSpheres() {
    Scene scene = lineScene({makeSphere(glm::vec3(-1.4f, 0.0f, 4.0f), 1.0f, 96, 48), makeSphere(glm::vec3(3.0f, 0.0f, -4.0f), 1.0f, 96, 48)}, 480,
                            240, glm::vec3(0.0f, 0.0f, 10.0f), 4.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.0f);
    scene.lines.kinds = kLineOutline;
    return scene;
}

// A sheet folded along z = 0, the fold fading along x: its crease (kinds: crease only) runs from
// the sheet's left border and stops freely where the fold's angle falls under creaseAngle (30
// degrees: slope 0.27, at x = 0.93). Seen from above.
Scene fadingFold() {
    TriangleMesh mesh;
    const int columns = 100;
    for (int i = 0; i <= columns; ++i) {
        const float x = -3.0f + 5.0f * float(i) / float(columns);
        const float slope = (2.0f - x) / 4.0f;
        for (const float z : {-1.0f, 0.0f, 1.0f}) {
            mesh.positions.emplace_back(x, -slope * std::fabs(z), z);
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
    }
    for (unsigned i = 0; i < unsigned(columns); ++i)
        for (unsigned j = 0; j < 2; ++j) {
            const unsigned a = 3 * i + j, b = a + 1, c = a + 3, d = a + 4;
            mesh.triangles.emplace_back(a, b, d);
            mesh.triangles.emplace_back(a, d, c);
        }
    mesh.source = "fading fold";
    Scene scene = lineScene({mesh}, 400, 200, glm::vec3(-0.5f, 8.0f, 0.0f), 4.0f);
    scene.camera.target = glm::vec3(-0.5f, 0.0f, 0.0f);
    scene.camera.up = glm::vec3(0.0f, 0.0f, -1.0f);
    scene.lines.kinds = kLineCrease;
    // Where the fold's angle nears creaseAngle the crease breaks into dashes, which minLength
    // would drop; this measures the taper of the stroke as the line pass finds it.
    scene.lines.minLength = 0.0f;
    return scene;
}

// The crease's width in each column: its strength summed down the column.
std::vector<double> columnWidths(const Framebuffer& fb) {
    std::vector<double> widths(std::size_t(fb.width), 0.0);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            if (fb.lineKind[k] == kLineCrease) widths[std::size_t(x)] += fb.lineStrength[k];
        }
    return widths;
}

}  // namespace

TEST(LineStyling, TheWidthFollowsTheDepthBetweenTheNearAndFarDistances) {
    Scene scene = nearAndFarSpheres();
    const Framebuffer constant = renderLines(scene);
    EXPECT_NEAR(outlineWidth(constant, true), 4.0, 0.4);
    EXPECT_NEAR(outlineWidth(constant, false), 4.0, 0.4);
    // The outline's points lie about 6 and 14 from the eye: 4 pixels near, 1 far.
    scene.lines.nearDistance = 6.0f;
    scene.lines.farDistance = 14.0f;
    scene.lines.farWidth = 1.0f;
    const Framebuffer reduced = renderLines(scene);
    const double nearWidth = outlineWidth(reduced, true), farWidth = outlineWidth(reduced, false);
    EXPECT_NEAR(nearWidth, 4.0, 0.45);
    EXPECT_NEAR(farWidth, 1.0, 0.25);
    // And the other way round: thin near, wide far.
    scene.lines.width = 1.0f;
    scene.lines.farWidth = 4.0f;
    const Framebuffer grown = renderLines(scene);
    EXPECT_NEAR(outlineWidth(grown, true), 1.0, 0.25);
    EXPECT_NEAR(outlineWidth(grown, false), 4.0, 0.45);
}

TEST(LineStyling, TheTaperNarrowsAStrokeToNothingAtItsFreeEndOnly) {
    Scene scene = fadingFold();
    const std::vector<double> full = columnWidths(renderLines(scene));
    // Where the untapered crease stops: the last column it covers at half its width.
    int end = -1;
    for (int x = 0; x < int(full.size()); ++x)
        if (full[std::size_t(x)] > 2.0) end = x;
    ASSERT_GT(end, 250);
    ASSERT_LT(end, 380);
    scene.lines.taper = 40.0f;
    const std::vector<double> tapered = columnWidths(renderLines(scene));
    // Away from the ends (more than the taper from both: the sheet's left border, where the crease
    // starts, is a free end too, about 135 pixels before the other) the width is the style's, as
    // without the taper.
    int compared = 0;
    for (int x = end - 85; x < end - 50; ++x, ++compared) {
        EXPECT_NEAR(tapered[std::size_t(x)], 4.0, 0.4) << "column " << x;
        EXPECT_NEAR(tapered[std::size_t(x)], full[std::size_t(x)], 0.05) << "column " << x;
    }
    EXPECT_EQ(compared, 35);
    // Towards the free end it narrows: a quarter of the taper from the end under half its width,
    // halfway about half, and nothing past the end.
    EXPECT_LT(tapered[std::size_t(end - 10)], 0.5 * full[std::size_t(end - 10)]);
    EXPECT_NEAR(tapered[std::size_t(end - 20)], 0.5 * full[std::size_t(end - 20)], 0.6);
    EXPECT_GT(tapered[std::size_t(end - 30)], tapered[std::size_t(end - 20)]);
    EXPECT_GT(tapered[std::size_t(end - 20)], tapered[std::size_t(end - 10)]);
    // No dot of full width at the tip (a crossing the chain joins to nothing is tapered away too).
    for (int x = end - 6; x <= end + 2; ++x) EXPECT_LT(tapered[std::size_t(x)], 1.0) << "column " << x;
    double after = 0.0;
    for (int x = end + 3; x < int(tapered.size()); ++x) after += tapered[std::size_t(x)];
    EXPECT_LT(after, 0.5);
}

TEST(LineStyling, StyledStrokesAreTheSameForAnyThreadCount) {
    Scene scene = fadingFold();
    scene.lines.kinds = kLineAllKinds;
    scene.lines.taper = 25.0f;
    scene.lines.farWidth = 1.5f;
    scene.lines.nearDistance = 7.0f;
    scene.lines.farDistance = 9.0f;
    const Framebuffer one = renderLines(scene, 1);
    const Framebuffer many = renderLines(scene, 0);
    EXPECT_EQ(one.lineStrength, many.lineStrength);
    EXPECT_EQ(one.color, many.color);
}

TEST(LineStrokes, ChainsWeldEqualPointsAndMeasureAlongTheStrokeToItsFreeEnds) {
    // A polyline 0-1-2-3 along x (lengths 1, 2, 3), a closed triangle, a T junction and a
    // point segment where a line stops inside its cell.
    std::vector<StrokeSegment> s = {
        {{10, 10}, {11, 10}}, {{11, 10}, {13, 10}}, {{13, 10}, {16, 10}},                      // 0-2: open polyline
        {{30, 30}, {34, 30}}, {{34, 30}, {30, 33}}, {{30, 33}, {30, 30}},                      // 3-5: closed loop
        {{50, 50}, {52, 50}}, {{52, 50}, {54, 50}}, {{52, 50}, {52, 53}},                      // 6-8: a T
        {{70, 70}, {71, 70}}, {{71, 70}, {71, 70}},                                            // 9-10: ends in a point segment
        {{0.5, 40}, {3, 40}},                                                                   // 11: from the image's border
        {{80, 80}, {80, 80}}, {{80, 80}, {80, 80}},                                            // 12-13: a lone dot (two cells' point segments)
    };
    const StrokeChains c = chainStrokes(s, 100.0, 100.0, 1.0);
    ASSERT_EQ(c.stroke.size(), s.size());
    EXPECT_EQ(c.stroke[0], c.stroke[2]);
    EXPECT_NE(c.stroke[0], c.stroke[3]);
    EXPECT_EQ(c.stroke[6], c.stroke[8]);
    EXPECT_EQ(c.stroke[9], c.stroke[10]);
    EXPECT_DOUBLE_EQ(c.strokeLength[c.stroke[0]], 6.0);
    EXPECT_DOUBLE_EQ(c.strokeLength[c.stroke[6]], 7.0);
    // Along the polyline: the nearer of its two ends.
    EXPECT_DOUBLE_EQ(c.toEndA[0], 0.0);
    EXPECT_DOUBLE_EQ(c.toEndB[0], 1.0);
    EXPECT_DOUBLE_EQ(c.toEndA[2], 3.0);
    EXPECT_DOUBLE_EQ(c.toEndB[2], 0.0);
    // A closed loop has no end.
    for (int k = 3; k <= 5; ++k) EXPECT_TRUE(std::isinf(c.toEndA[std::size_t(k)]) && std::isinf(c.toEndB[std::size_t(k)]));
    // The junction continues the line: its three arms end at their tips only.
    EXPECT_DOUBLE_EQ(c.toEndB[6], 2.0);
    EXPECT_DOUBLE_EQ(c.toEndA[8], 2.0);
    EXPECT_DOUBLE_EQ(c.toEndB[8], 0.0);
    // The point segment leaves its point a free end.
    EXPECT_DOUBLE_EQ(c.toEndB[9], 0.0);
    EXPECT_DOUBLE_EQ(c.toEndA[9], 0.0);
    // The frame cuts segment 11 at the border: only its inner end is free.
    EXPECT_DOUBLE_EQ(c.toEndA[11], 2.5);
    EXPECT_DOUBLE_EQ(c.toEndB[11], 0.0);
    // A lone dot is a stroke without length: its own end.
    EXPECT_EQ(c.stroke[12], c.stroke[13]);
    EXPECT_DOUBLE_EQ(c.strokeLength[c.stroke[12]], 0.0);
    EXPECT_DOUBLE_EQ(c.toEndA[12], 0.0);
    // Deterministic: the same segments give the same chains.
    const StrokeChains again = chainStrokes(s, 100.0, 100.0, 1.0);
    EXPECT_EQ(again.stroke, c.stroke);
    EXPECT_EQ(again.toEndA, c.toEndA);
}
