// The contour line kind (tracer/embree/lines/contour_edges.hpp): on a sphere it is the outline;
// on a torus seen from above it also runs inside the object where the tube folds behind itself,
// on every fold the depth kind finds and on more (where the jump is below its threshold); a sine
// sheet seen at a grazing angle gets one along each visible crest and a flat sheet none; an open
// sheet's border close in front of the rest of its mesh is one (the sheet ends there); it is
// the same for any thread count; its render pass line.contour holds it; and the cel preset draws
// it where other styles keep their kinds.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <celray/aovs.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_preset.hpp>
#include "tests/tracer/line_scenes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

Framebuffer withKinds(Scene scene, std::uint8_t kinds, int threads = 0) {
    scene.lines.kinds = kinds;
    return renderLines(scene, threads);
}

// A pixel whose 5x5 neighbourhood sees only the object: a line there lies inside it.
bool interior(const Framebuffer& fb, int x, int y) {
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const int i = std::clamp(x + dx, 0, fb.width - 1), j = std::clamp(y + dy, 0, fb.height - 1);
            if (fb.records[std::size_t(j) * std::size_t(fb.width) + std::size_t(i)].object == kNoHit) return false;
        }
    return true;
}

bool lineWithin(const Framebuffer& fb, int x, int y, int radius, LineKind kind) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int i = x + dx, j = y + dy;
            if (i < 0 || j < 0 || i >= fb.width || j >= fb.height) continue;
            const std::size_t k = std::size_t(j) * std::size_t(fb.width) + std::size_t(i);
            if (fb.lineKind[k] == kind && fb.lineStrength[k] > 0.25f) return true;
        }
    return false;
}

// y = amplitude * sin(x * frequency) over [-size, size]^2: a sheet with crests along z.
TriangleMesh sineSheet(float size, float amplitude, float frequency, int cells) {
    MeshArrays arrays;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float x = -size + 2.0f * size * float(i) / float(cells), z = -size + 2.0f * size * float(j) / float(cells);
            arrays.positions.emplace_back(x, amplitude * std::sin(x * frequency), z);
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const std::uint32_t v = std::uint32_t(j * (cells + 1) + i);
            arrays.triangles.emplace_back(v, v + std::uint32_t(cells + 1), v + 1);
            arrays.triangles.emplace_back(v + 1, v + std::uint32_t(cells + 1), v + std::uint32_t(cells + 2));
        }
    return *meshFromArrays(arrays, "sine sheet").mesh;
}

}  // namespace

TEST(ContourLines, OnASphereTheContourIsTheOutline) {
    const Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 64, 32)}, 200, 150, glm::vec3(0.3f, 0.8f, 4.0f), 2.0f);
    const Framebuffer contour = withKinds(scene, kLineContour), outline = withKinds(scene, kLineOutline);
    double sumContour = 0.0, sumOutline = 0.0, largest = 0.0;
    for (std::size_t k = 0; k < contour.lineStrength.size(); ++k) {
        sumContour += contour.lineStrength[k], sumOutline += outline.lineStrength[k];
        largest = std::max(largest, double(std::fabs(contour.lineStrength[k] - outline.lineStrength[k])));
        if (contour.lineStrength[k] > 0.0f) EXPECT_EQ(contour.lineKind[k], kLineContour);
    }
    ASSERT_GT(sumOutline, 500.0);
    EXPECT_NEAR(sumContour / sumOutline, 1.0, 0.01);
    EXPECT_LT(largest, 0.1) << "the same line to a small part of a pixel";
    // Drawn with the outline, the outline keeps the silhouette: no contour is left on a convex object.
    EXPECT_EQ(countKind(withKinds(scene, kLineOutline | kLineContour), kLineContour), 0);
}

TEST(ContourLines, ATorusFromAboveFoldsInsideItselfBeyondWhatDepthFinds) {
    const Scene scene = lineScene({makeTorus(glm::vec3(0.0f), 1.0f, 0.4f, 96, 48)}, 240, 180, glm::vec3(0.0f, 1.6f, 3.2f), 2.0f);
    const Framebuffer contour = withKinds(scene, kLineContour), depth = withKinds(scene, kLineDepth);
    int contourInside = 0, depthInside = 0, depthMissed = 0;
    for (int y = 0; y < contour.height; ++y)
        for (int x = 0; x < contour.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(contour.width) + std::size_t(x);
            if (!interior(contour, x, y)) continue;
            contourInside += contour.lineStrength[k] > 0.5f;
            if (depth.lineStrength[k] > 0.5f) {
                ++depthInside;
                depthMissed += !lineWithin(contour, x, y, 1, kLineContour);
            }
        }
    EXPECT_GT(depthInside, 50) << "the tube in front of the hole is a depth jump too";
    EXPECT_EQ(depthMissed, 0) << "every fold depth finds is a contour";
    EXPECT_GT(contourInside, depthInside + depthInside / 5) << "where the fold meets the far tube the jump falls below the threshold";
}

TEST(ContourLines, ASineSheetAtAGrazingAngleHasOneAlongEachVisibleCrestAndAFlatOneNone) {
    const float frequency = 3.0f;
    Scene scene = lineScene({sineSheet(2.0f, 0.25f, frequency, 160)}, 240, 160, glm::vec3(0.0f, 0.9f, 0.0f), 2.0f);
    scene.camera.eye = glm::vec3(-3.5f, 0.9f, 0.0f);  // along x, low: each crest hides the trough behind it
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.0f);
    const Framebuffer fb = withKinds(scene, kLineContour);
    const int lines = countKind(fb, kLineContour);
    EXPECT_GT(lines, 300);
    // Each contour pixel lies near where the sheet turns away: above a crest's front slope, the
    // ray's height gain over the surface changes sign. Checked through the hits: the visible point
    // just above a line pixel is farther than the one below it (the fold hides the trough behind).
    int checked = 0, behind = 0;
    for (int y = 3; y + 3 < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            if (fb.lineKind[k] != kLineContour || fb.lineStrength[k] < 0.99f) continue;
            const PixelRecord &above = fb.records[k - 3 * std::size_t(fb.width)], &below = fb.records[k + 3 * std::size_t(fb.width)];
            if (above.object == kNoHit || below.object == kNoHit) continue;
            ++checked;
            behind += above.depth > below.depth;
        }
    EXPECT_GT(checked, 100);
    EXPECT_GT(behind, checked * 9 / 10);
    // A flat sheet folds nowhere; its border, against the background, is the outline's.
    EXPECT_EQ(countKind(withKinds(lineScene({sineSheet(2.0f, 0.0f, frequency, 40)}, 240, 160, scene.camera.eye, 2.0f),
                                  kLineOutline | kLineContour),
                        kLineContour),
              0);
}

TEST(ContourLines, AFlapCloseInFrontOfItsOwnMeshIsOutlinedByItsBorder) {
    // One mesh of two open squares of two triangles each: a wall and, 0.03 in front of it, a flap
    // a tenth its area (a dewlap, a tuft: a sheet that ends close to the body). The gap is far
    // under the flap's edges (1.0), so only the border, not a fold, can mark the flap; drawn as
    // two objects, the outline marks the same line.
    auto square = [](MeshArrays& arrays, glm::vec3 corner, float size) {
        const std::uint32_t v = std::uint32_t(arrays.positions.size());
        for (const glm::vec2 c : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)})
            arrays.positions.push_back(corner + glm::vec3(c * size, 0.0f));
        arrays.triangles.emplace_back(v, v + 1, v + 2);
        arrays.triangles.emplace_back(v, v + 2, v + 3);
    };
    MeshArrays both, wall, flap;
    square(both, glm::vec3(-1.6f, -1.6f, 0.0f), 3.2f);
    square(both, glm::vec3(-0.5f, -0.5f, 0.03f), 1.0f);
    square(wall, glm::vec3(-1.6f, -1.6f, 0.0f), 3.2f);
    square(flap, glm::vec3(-0.5f, -0.5f, 0.03f), 1.0f);
    const glm::vec3 eye(0.6f, 0.4f, 4.0f);
    const Framebuffer contour = withKinds(lineScene({*meshFromArrays(both, "wall and flap").mesh}, 200, 150, eye, 2.0f), kLineContour);
    const Framebuffer outline = withKinds(
        lineScene({*meshFromArrays(wall, "wall").mesh, *meshFromArrays(flap, "flap").mesh}, 200, 150, eye, 2.0f), kLineOutline);
    int inside = 0, outlined = 0, matched = 0;
    for (int y = 0; y < contour.height; ++y)
        for (int x = 0; x < contour.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(contour.width) + std::size_t(x);
            if (!interior(contour, x, y)) continue;
            outlined += outline.lineStrength[k] > 0.5f;
            if (contour.lineStrength[k] > 0.5f) {
                ++inside;
                matched += lineWithin(outline, x, y, 1, kLineOutline);
            }
        }
    ASSERT_GT(outlined, 100) << "the flap's outline against the wall";
    EXPECT_GT(inside, outlined * 9 / 10) << "the flap's border is drawn where it lies over the wall";
    EXPECT_GT(matched, inside * 95 / 100) << "and only there";
}

TEST(ContourLines, SameForAnyThreadCount) {
    const Scene scene = lineScene({makeTorus(glm::vec3(0.0f), 1.0f, 0.4f, 64, 32)}, 160, 120, glm::vec3(0.0f, 1.6f, 3.2f), 2.0f);
    const Framebuffer one = withKinds(scene, kLineAllKinds, 1);
    for (const int threads : {2, 7}) {
        const Framebuffer other = withKinds(scene, kLineAllKinds, threads);
        EXPECT_EQ(other.lineStrength, one.lineStrength) << threads;
        EXPECT_EQ(other.lineKind, one.lineKind) << threads;
    }
    EXPECT_GT(countKind(one, kLineContour), 50);
}

TEST(ContourLines, TheCelPresetDrawsContoursAndOtherStylesKeepTheirKinds) {
    EXPECT_TRUE(presetByName("cel").lineKinds & kLineContour);
    for (const char* name : {"seed", "point", "soft"}) EXPECT_EQ(presetByName(name).lineKinds, kLineDefaultKinds) << name;
    EXPECT_EQ(LineStyle().kinds, kLineDefaultKinds);
    EXPECT_STREQ(lineKindName(kLineContour), "contour");
    const auto cel = parseSceneDescription(R"({"toon": {"preset": "cel"}, "lines": {"width": 3}, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(cel.scene.lines.kinds, kLineDefaultKinds | kLineContour);
    const auto named = parseSceneDescription(R"({"toon": {"preset": "cel"}, "lines": {"kinds": ["outline"]}, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(named.scene.lines.kinds, kLineOutline);
    const auto plain = parseSceneDescription(R"({"lines": true, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(plain.scene.lines.kinds, kLineDefaultKinds);
    const auto listed = parseSceneDescription(R"({"lines": {"kinds": ["contour", "outline"]}, "objects": [{"mesh": "m.obj"}]})", "s.json");
    EXPECT_EQ(listed.scene.lines.kinds, kLineContour | kLineOutline);
}

TEST(ContourLines, ItsRenderPassHoldsTheContourStrength) {
    Scene scene = lineScene({makeTorus(glm::vec3(0.0f), 1.0f, 0.4f, 64, 32)}, 160, 120, glm::vec3(0.0f, 1.6f, 3.2f), 2.0f);
    scene.lines.kinds = kLineOutline | kLineContour;
    const TraceScene traced(scene);
    const AovRender rendered = renderWithAovs(scene, traced);
    const std::vector<float>* contour = rendered.passes.find("line.contour");
    const std::vector<float>* line = rendered.passes.find("line");
    ASSERT_NE(contour, nullptr);
    ASSERT_NE(line, nullptr);
    EXPECT_EQ(rendered.passes.find("line.depth"), nullptr) << "a kind no style draws has no pass";
    const Framebuffer fb = renderLines(scene);
    int strong = 0;
    for (std::size_t k = 0; k < contour->size(); ++k) {
        EXPECT_LE((*contour)[k], (*line)[k]);
        strong += (*contour)[k] > 0.5f;
        if (fb.lineKind[k] == kLineContour) EXPECT_FLOAT_EQ((*contour)[k], fb.lineStrength[k]) << k;
    }
    EXPECT_GT(strong, 50);
}

TEST(ContourLines, UnderAnOrthographicCameraTheSphereContourIsStillTheOutline) {
    // The contour test is made in the image (clip w = 1 under a parallel projection): the same
    // outline as the outline kind, on the circle of the sphere's radius across the view.
    Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 64, 32)}, 200, 150, glm::vec3(0.3f, 0.8f, 4.0f), 2.0f);
    scene.camera.type = CameraType::Orthographic;
    scene.camera.size = 3.0f;
    const Framebuffer contour = withKinds(scene, kLineContour), outline = withKinds(scene, kLineOutline);
    double sumContour = 0.0, sumOutline = 0.0, weighted = 0.0;
    for (std::size_t k = 0; k < contour.lineStrength.size(); ++k) {
        sumContour += contour.lineStrength[k], sumOutline += outline.lineStrength[k];
        const double x = double(k % std::size_t(contour.width)) + 0.5, y = double(k / std::size_t(contour.width)) + 0.5;
        weighted += contour.lineStrength[k] * std::hypot(x - 100.0, y - 75.0);
    }
    ASSERT_GT(sumOutline, 300.0);
    EXPECT_NEAR(sumContour / sumOutline, 1.0, 0.02);
    EXPECT_NEAR(weighted / sumContour, 150.0 / 3.0, 1.5) << "the line's mean distance from the centre: radius / size of the height";
}
