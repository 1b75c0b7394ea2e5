// Feature lines from rays: where each kind must and must not appear, their width, their
// stability under a small camera move, and their determinism.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

#include <celray/scene_file.hpp>
#include "tests/support/test_support.hpp"
#include "tests/tracer/line_scenes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The image-plane radius of a sphere of radius r centred on the view axis at distance d.
double screenRadius(const Scene& scene, double r, double d) {
    const double angle = std::asin(r / d);
    return std::tan(angle) / std::tan(double(scene.camera.fovy) * kPi / 360.0) * 0.5 * scene.image.height;
}

float bilinear(const Framebuffer& fb, double px, double py) {
    const double x = px - 0.5, y = py - 0.5;
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int i, int j) {
        i = std::clamp(i, 0, fb.width - 1), j = std::clamp(j, 0, fb.height - 1);
        return double(fb.lineStrength[std::size_t(j) * std::size_t(fb.width) + std::size_t(i)]);
    };
    return float((1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1)));
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::size_t(std::lround(p * double(v.size() - 1)))];
}

}  // namespace

TEST(FeatureLines, CubeCreasesLieOnItsVisibleEdgesAndVanishAboveNinetyDegrees) {
    const float width = 2.0f;
    Scene scene = lineScene({makeCube(1.0f)}, 320, 240, glm::vec3(3.2f, 2.6f, 4.0f), width);
    const glm::dvec2 corner = toPixel(scene, glm::vec3(1, 1, 1));
    const glm::dvec2 ends[3] = {toPixel(scene, glm::vec3(1, 1, -1)), toPixel(scene, glm::vec3(-1, 1, 1)), toPixel(scene, glm::vec3(1, -1, 1))};
    double length = 0.0;
    for (const glm::dvec2& e : ends) length += glm::length(e - corner);
    for (const float angle : {30.0f, 89.0f}) {
        scene.lines.creaseAngle = angle;
        const Framebuffer fb = renderLines(scene);
        double strength = 0.0;
        int pixels = 0;
        for (int y = 0; y < fb.height; ++y)
            for (int x = 0; x < fb.width; ++x) {
                const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
                if (fb.lineKind[k] != kLineCrease || fb.lineStrength[k] <= 0.0f) continue;
                ++pixels;
                strength += fb.lineStrength[k];
                double nearest = 1e9;
                for (const glm::dvec2& e : ends) nearest = std::min(nearest, distanceToSegment({x + 0.5, y + 0.5}, corner, e));
                EXPECT_LE(nearest, width / 2 + 1.0) << "a crease pixel off every visible edge at " << x << "," << y;
            }
        EXPECT_GT(pixels, int(length)) << "crease angle " << angle;
        // The summed coverage of a band is its length times its width (less where the three meet).
        EXPECT_NEAR(strength, length * width, 0.15 * length * width) << "crease angle " << angle;
    }
    scene.lines.creaseAngle = 91.0f;
    EXPECT_EQ(countKind(renderLines(scene), kLineCrease), 0);
}

TEST(FeatureLines, SmoothSphereHasAnOutlineAndNoCrease) {
    const Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 64, 32)}, 240, 240, glm::vec3(0.3f, 0.8f, 4.0f), 2.0f);
    const Framebuffer fb = renderLines(scene);
    EXPECT_EQ(countKind(fb, kLineCrease), 0);
    EXPECT_EQ(countKind(fb, kLineDepth), 0);
    EXPECT_GT(countKind(fb, kLineOutline), 200);
}

TEST(FeatureLines, OneObjectInFrontOfItselfDrawsADepthLineAlongTheFrontOutline) {
    const float width = 2.0f;
    const TriangleMesh twoSpheres = mergeMeshes(makeSphere(glm::vec3(0.0f), 1.0f, 96, 48), makeSphere(glm::vec3(0, 0, 1.5f), 0.4f, 96, 48));
    const Scene scene = lineScene({twoSpheres}, 300, 300, glm::vec3(0, 0, 6), width);
    const Framebuffer fb = renderLines(scene);
    const double radius = screenRadius(scene, 0.4, 4.5);
    const glm::dvec2 centre = toPixel(scene, glm::vec3(0, 0, 1.5f));
    int pixels = 0;
    double strength = 0.0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            if (fb.lineKind[k] != kLineDepth || fb.lineStrength[k] <= 0.0f) continue;
            ++pixels;
            strength += fb.lineStrength[k];
            EXPECT_NEAR(glm::length(glm::dvec2(x + 0.5, y + 0.5) - centre), radius, width / 2 + 1.0) << x << "," << y;
        }
    EXPECT_GT(pixels, 0);
    EXPECT_NEAR(strength, 2 * kPi * radius * width, 0.1 * 2 * kPi * radius * width);
    EXPECT_EQ(countKind(fb, kLineCrease), 0);
}

TEST(FeatureLines, TwoMaterialsOnOneMeshMeetInAMaterialLine) {
    const float width = 2.0f;
    TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 1.0f, 64, 32);
    sphere.materialSlots.resize(sphere.triangles.size());
    for (std::size_t k = 0; k < sphere.triangles.size(); ++k) {
        const glm::uvec3 t = sphere.triangles[k];
        const float y = sphere.positions[t.x].y + sphere.positions[t.y].y + sphere.positions[t.z].y;
        sphere.materialSlots[k] = y > 0.0f ? 1 : 0;
    }
    Scene scene = lineScene({sphere}, 240, 240, glm::vec3(0, 0, 5), width);
    scene.objects[0].materials = {Material{}, Material{}};
    scene.objects[0].materials[1].diffuseColor = glm::vec3(0.1f, 0.2f, 0.9f);
    const Framebuffer fb = renderLines(scene);
    int pixels = 0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t k = std::size_t(y) * std::size_t(fb.width) + std::size_t(x);
            if (fb.lineKind[k] != kLineMaterial || fb.lineStrength[k] <= 0.0f) continue;
            ++pixels;
            EXPECT_LE(std::fabs(y + 0.5 - fb.height / 2.0), width / 2 + 1.0) << "material line off the equator at " << x << "," << y;
        }
    const double diameter = 2 * screenRadius(scene, 1.0, 5.0);
    EXPECT_GT(pixels, int(diameter));
}

TEST(FeatureLines, GrazingGroundPlaneWithoutTheSilhouetteLineHasNoBlackSlab) {
    Scene scene = lineScene({makeGroundPlane(30.0f, 0.0f, 8)}, 320, 200, glm::vec3(0.0f, 0.7f, 9.0f), 2.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.0f);
    scene.objects[0].material.ambientColor = glm::vec3(0.3f);
    scene.toon.silhouetteLine = true;
    int silhouette = 0;
    for (const PixelRecord& r : renderLines(scene).records) silhouette += r.silhouette;
    EXPECT_GT(silhouette, 2000) << "the seed's N.V line should blacken the far part of the plane";

    scene.toon.silhouetteLine = false;
    const Framebuffer fb = renderLines(scene);
    int black = 0, covered = 0, lines = 0;
    for (std::size_t k = 0; k < fb.records.size(); ++k) {
        silhouette = 0;
        if (fb.records[k].object == kNoHit) continue;
        ++covered;
        EXPECT_FALSE(fb.records[k].silhouette);
        lines += fb.lineStrength[k] > 0.0f;
        if (fb.lineStrength[k] == 0.0f && glm::all(glm::lessThan(glm::vec3(fb.color[k]), glm::vec3(0.01f)))) ++black;
    }
    EXPECT_GT(covered, 10000);
    EXPECT_EQ(black, 0);
    // Lines only along the plane's border against the sky, never across it.
    EXPECT_LT(lines, 4 * fb.width);
}

TEST(FeatureLines, SphereOutlineWidthIsTheStyleWidthNearAndFar) {
    for (const double distance : {3.0, 12.0}) {
        for (const float width : {1.0f, 2.0f, 4.0f, 8.0f}) {
            const Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 128, 64)}, 400, 400, glm::vec3(0, 0, float(distance)), width);
            const Framebuffer fb = renderLines(scene);
            const double radius = screenRadius(scene, 1.0, distance);
            const glm::dvec2 centre(200.0, 200.0);
            std::vector<double> widths, errors;
            for (int a = 0; a < 720; ++a) {
                const glm::dvec2 dir(std::cos(a * kPi / 360.0), std::sin(a * kPi / 360.0));
                double first = -1.0, last = -1.0;
                for (double r = radius - 2.0 * width - 2.0; r <= radius + 2.0 * width + 2.0; r += 0.01) {
                    const glm::dvec2 p = centre + dir * r;
                    if (bilinear(fb, p.x, p.y) >= 0.5f) {
                        if (first < 0.0) first = r;
                        last = r;
                    }
                }
                ASSERT_GE(first, 0.0) << "no line at angle " << a / 2.0 << " width " << width;
                widths.push_back(last - first);
                errors.push_back(std::fabs(last - first - width));
            }
            EXPECT_NEAR(percentile(widths, 0.5), width, 0.25) << "distance " << distance << " width " << width;
            EXPECT_LE(percentile(errors, 0.95), 0.5) << "distance " << distance << " width " << width;
        }
    }
}

TEST(FeatureLines, ByteIdenticalForOneTwoAndSevenThreadsAndAnyTileOrder) {
    Scene scene = lineScene({makeCube(0.7f), mergeMeshes(makeSphere(glm::vec3(1.4f, 0, 0), 0.6f, 48, 24), makeTorus(glm::vec3(-1.4f, 0, 0), 0.6f, 0.2f, 48, 24))},
                            157, 101, glm::vec3(2.0f, 2.5f, 5.0f), 3.0f);
    scene.image.samples = 3;
    const Framebuffer reference = renderLines(scene, 1);
    ASSERT_FALSE(reference.lineStrength.empty());
    for (const int threads : {1, 2, 7})
        for (const TileOrder order : {TileOrder::Rows, TileOrder::Scrambled}) {
            const Framebuffer fb = renderLines(scene, threads, order);
            EXPECT_EQ(0, std::memcmp(fb.color.data(), reference.color.data(), fb.color.size() * sizeof(glm::vec4))) << threads << " threads";
            EXPECT_EQ(fb.lineStrength, reference.lineStrength) << threads << " threads";
            EXPECT_EQ(fb.lineKind, reference.lineKind) << threads << " threads";
        }
}

TEST(FeatureLines, AQuarterPixelCameraShiftChangesTheLinesByUnderTwoPercent) {
    Scene scene = lineScene({makeCube(0.7f), makeSphere(glm::vec3(1.5f, 0, 0), 0.6f, 64, 32), makeTorus(glm::vec3(-1.5f, 0, 0), 0.6f, 0.2f, 64, 32)},
                            480, 320, glm::vec3(2.0f, 2.5f, 6.0f), 2.0f);
    auto total = [](const Framebuffer& fb) {
        double sum = 0.0;
        for (const float s : fb.lineStrength) sum += s;
        return sum;
    };
    const double before = total(renderLines(scene));
    // A quarter pixel at the target's distance, along the camera's right vector.
    const double distance = glm::length(scene.camera.eye - scene.camera.target);
    const double pixel = 2.0 * distance * std::tan(double(scene.camera.fovy) * kPi / 360.0) / scene.image.height;
    const glm::vec3 right = glm::normalize(glm::cross(scene.camera.target - scene.camera.eye, scene.camera.up));
    for (const glm::vec3 shift : {right, glm::normalize(glm::cross(right, scene.camera.target - scene.camera.eye))}) {
        Scene moved = scene;
        moved.camera.eye += shift * float(0.25 * pixel);
        moved.camera.target += shift * float(0.25 * pixel);
        const double after = total(renderLines(moved));
        EXPECT_LE(std::fabs(after - before) / before, 0.02) << before << " -> " << after;
    }
}

TEST(FeatureLines, NoLinesLeavesTheImageAsItWas) {
    Scene scene = lineScene({makeCube(1.0f)}, 120, 90, glm::vec3(3.2f, 2.6f, 4.0f), 2.0f);
    scene.lines.enabled = false;
    const Framebuffer off = renderLines(scene);
    EXPECT_TRUE(off.lineStrength.empty());
    scene.lines.enabled = true;
    scene.lines.kinds = kLineNone;
    const Framebuffer none = renderLines(scene);
    EXPECT_EQ(0, std::memcmp(off.color.data(), none.color.data(), off.color.size() * sizeof(glm::vec4)));
}

TEST(FeatureLines, AFinerGridOrEvenSamplingTracesItsOwnGridAndKeepsTheWidth) {
    // quality 2 (a half-pixel grid) and an even sample count (no sample at the pixel centre) both
    // trace the grid themselves instead of reading the render's pixel-centre hits.
    for (const bool finer : {false, true}) {
        Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 96, 48)}, 200, 200, glm::vec3(0, 0, 4), 3.0f);
        if (finer)
            scene.lines.quality = 2;
        else
            scene.image.samples = 2;
        const Framebuffer fb = renderLines(scene);
        double strength = 0.0;
        for (const float s : fb.lineStrength) strength += s;
        const double radius = screenRadius(scene, 1.0, 4.0);
        EXPECT_NEAR(strength, 2 * kPi * radius * 3.0, 0.03 * 2 * kPi * radius * 3.0) << (finer ? "quality 2" : "samples 2");
    }
}

TEST(FeatureLines, TheShowcaseScenesMoveLessThanTwoPercentUnderAQuarterPixelShift) {
    for (const char* name : {"lowpoly", "smooth"}) {
        SceneLoadOptions load;
        load.width = 640;
        load.height = 360;
        const Scene scene = loadSceneFile(sourceDir() + "/scenes/" + name + ".json", load).scene;
        auto total = [](const Framebuffer& fb) {
            double sum = 0.0;
            for (const float s : fb.lineStrength) sum += s;
            return sum;
        };
        const double before = total(renderLines(scene));
        ASSERT_GT(before, 1000.0) << name;
        const glm::vec3 forward = scene.camera.target - scene.camera.eye;
        const double pixel = 2.0 * glm::length(forward) * std::tan(double(scene.camera.fovy) * kPi / 360.0) / scene.image.height;
        const glm::vec3 right = glm::normalize(glm::cross(forward, scene.camera.up));
        for (const glm::vec3 shift : {right, glm::normalize(glm::cross(right, forward))}) {
            Scene moved = scene;
            moved.camera.eye += shift * float(0.25 * pixel);
            moved.camera.target += shift * float(0.25 * pixel);
            const double after = total(renderLines(moved));
            std::printf("%s: summed line coverage %.1f -> %.1f (%.3f %%)\n", name, before, after, 100.0 * std::fabs(after - before) / before);
            EXPECT_LE(std::fabs(after - before) / before, 0.02) << name << ": " << before << " -> " << after;
        }
    }
}
