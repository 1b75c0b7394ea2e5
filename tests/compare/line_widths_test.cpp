// The line-width measurement on images drawn analytically here: bands of known width around a line
// or a circle, box-filtered (each pixel's value is the area of it the band covers) or binary.
#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/compare/line_widths.hpp"
#include <celray/procedural_meshes.hpp>
#include <celray/error.hpp>

using namespace celray;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Signed distance (pixels) from a point of the image plane to the band's centre line or circle.
using Distance = std::function<double(double x, double y)>;

Distance straightLine(double angleDegrees, double cx, double cy) {
    const double a = angleDegrees * kPi / 180.0;
    const double nx = -std::sin(a), ny = std::cos(a);  // the line runs along (cos a, sin a)
    return [=](double x, double y) { return (x - cx) * nx + (y - cy) * ny; };
}

Distance circle(double radius, double cx, double cy) {
    return [=](double x, double y) { return std::hypot(x - cx, y - cy) - radius; };
}

// Per pixel the fraction of its area within width/2 of the centre: exact away from the band's
// edges, 64x64 supersampled where an edge crosses the pixel (the area to 1/4096).
std::vector<float> boxFilteredBand(int w, int h, const Distance& distance, double width) {
    std::vector<float> image(std::size_t(w) * h, 0.0f);
    const double half = width / 2.0;
    constexpr int kSub = 64;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double d = std::fabs(distance(x + 0.5, y + 0.5));
            // A pixel reaches at most sqrt(2)/2 from its centre.
            if (d + 0.71 < half) {
                image[std::size_t(y) * w + x] = 1.0f;
                continue;
            }
            if (d - 0.71 > half) continue;
            int inside = 0;
            for (int j = 0; j < kSub; ++j)
                for (int i = 0; i < kSub; ++i)
                    inside += std::fabs(distance(x + (i + 0.5) / kSub, y + (j + 0.5) / kSub)) <= half;
            image[std::size_t(y) * w + x] = float(inside) / float(kSub * kSub);
        }
    return image;
}

// 1 where the pixel centre is within width/2 of the centre line, as a threshold test paints a line.
std::vector<float> binaryBand(int w, int h, const Distance& distance, double width) {
    std::vector<float> image(std::size_t(w) * h, 0.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) image[std::size_t(y) * w + x] = std::fabs(distance(x + 0.5, y + 0.5)) <= width / 2.0;
    return image;
}

constexpr int kSize = 160;

}  // namespace

TEST(LineWidths, BoxFilteredStraightLinesMeasureTheirWidthAtEveryAngle) {
    for (double width : {1.0, 2.0, 4.0, 8.0})
        for (double angle : {0.0, 17.0, 45.0, 80.0}) {
            // The centre off the pixel grid, so the edges fall at no special place within a pixel.
            const std::vector<float> image = boxFilteredBand(kSize, kSize, straightLine(angle, 80.37, 79.81), width);
            const LineWidthStats s = measureLineWidths(image, kSize, kSize);
            const std::string what = "width " + std::to_string(width) + " at " + std::to_string(angle) + " degrees";
            EXPECT_GT(s.count, 100u) << what;  // a line 160 pixels long, sampled along its length
            EXPECT_NEAR(s.median, width, 0.1) << what;
            EXPECT_NEAR(s.p95, width, 0.3) << what;
            EXPECT_NEAR(s.p5, width, 0.3) << what;
            EXPECT_LE(s.p5, s.median) << what;
            EXPECT_LE(s.median, s.p95) << what;
        }
}

TEST(LineWidths, EdgesAtAnyPlaceWithinThePixelMeasureTheSame) {
    // At 0 degrees every sample along the line sees the same edge phase: a crossing-distance
    // estimate would be off by up to 0.4 pixels for a 1-pixel line at some phases.
    for (double width : {1.0, 2.0, 3.5})
        for (double offset = 0.0; offset < 1.0; offset += 0.125) {
            const std::vector<float> image = boxFilteredBand(64, 64, straightLine(0.0, 32.0, 30.0 + offset), width);
            const LineWidthStats s = measureLineWidths(image, 64, 64);
            EXPECT_NEAR(s.median, width, 0.05) << "width " << width << ", centre at y " << 30.0 + offset;
        }
}

TEST(LineWidths, BoxFilteredCirclesMeasureTheirWidth) {
    for (double width : {1.0, 2.0, 4.0, 8.0}) {
        const std::vector<float> image = boxFilteredBand(kSize, kSize, circle(60.0, 80.3, 79.6), width);
        const LineWidthStats s = measureLineWidths(image, kSize, kSize);
        // Each of the circle's 2*pi*60 pixels of length lies in a row or column crossing.
        EXPECT_GT(s.count, 300u) << "width " << width;
        EXPECT_NEAR(s.median, width, 0.1) << "width " << width;
        EXPECT_NEAR(s.p95, width, 0.3) << "width " << width;
    }
}

TEST(LineWidths, ATentProfileMeasuresItsFullWidthAtHalfDarkness) {
    // The stencil method's strength falls linearly from 1 on the edge to 0 at a distance a: a tent,
    // half dark at a/2 either side, so its full width at half darkness is a. Sampled at the pixel
    // centres, as a per-pixel strength is.
    for (double a : {2.0, 4.0, 8.0})
        for (double angle : {0.0, 30.0}) {
            const Distance distance = straightLine(angle, 80.37, 79.81);
            std::vector<float> image(std::size_t(kSize) * kSize);
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x)
                    image[std::size_t(y) * kSize + x] = float(std::max(0.0, 1.0 - std::fabs(distance(x + 0.5, y + 0.5)) / a));
            const LineWidthStats s = measureLineWidths(image, kSize, kSize);
            EXPECT_NEAR(s.median, a, 0.1) << "half-base " << a << " at " << angle << " degrees";
            EXPECT_NEAR(s.p95, a, 0.3) << "half-base " << a << " at " << angle << " degrees";
        }
}

TEST(LineWidths, ABinaryBandOfFivePixelsMeasuresFive) {
    for (double angle : {0.0, 17.0, 45.0, 80.0}) {
        const std::vector<float> image = binaryBand(kSize, kSize, straightLine(angle, 80.37, 79.81), 5.0);
        const LineWidthStats s = measureLineWidths(image, kSize, kSize);
        EXPECT_GT(s.count, 100u) << angle << " degrees";
        EXPECT_NEAR(s.median, 5.0, 0.3) << angle << " degrees";
    }
    const std::vector<float> ring = binaryBand(kSize, kSize, circle(60.0, 80.3, 79.6), 5.0);
    EXPECT_NEAR(measureLineWidths(ring, kSize, kSize).median, 5.0, 0.3) << "a ring";
}

TEST(LineWidths, AnEmptyImageHasNoSamples) {
    const LineWidthStats s = measureLineWidths(std::vector<float>(64 * 48, 0.0f), 64, 48);
    EXPECT_EQ(s.count, 0u);
    EXPECT_EQ(s.rejected, 0u);
    EXPECT_EQ(s.median, 0.0);
    EXPECT_TRUE(s.samples.empty());
    EXPECT_EQ(measureLineWidths({}, 0, 0).count, 0u);
}

TEST(LineWidths, AFilledRegionIsNotALine) {
    // The lower half dark: its edge has no opposite side within maxWidth, as a black slab has none.
    std::vector<float> image(std::size_t(kSize) * kSize, 0.0f);
    for (std::size_t i = image.size() / 2; i < image.size(); ++i) image[i] = 1.0f;
    const LineWidthStats s = measureLineWidths(image, kSize, kSize);
    EXPECT_EQ(s.count, 0u);
    EXPECT_GT(s.rejected, 100u);
}

TEST(LineWidths, TooManySeedsAreSampledEvenlyAndTheSameWay) {
    const std::vector<float> image = boxFilteredBand(kSize, kSize, circle(60.0, 80.3, 79.6), 3.0);
    LineWidthOptions few;
    few.maxSamples = 50;
    const LineWidthStats a = measureLineWidths(image, kSize, kSize, few);
    const LineWidthStats b = measureLineWidths(image, kSize, kSize, few);
    EXPECT_LE(a.count + a.rejected, 50u);
    EXPECT_GE(a.count, 40u);
    EXPECT_NEAR(a.median, 3.0, 0.1);
    EXPECT_EQ(a.samples, b.samples);
}

TEST(LineWidths, SizeMismatchIsAnError) {
    EXPECT_THROW(measureLineWidths(std::vector<float>(10, 0.0f), 4, 4), Error);
}

TEST(LineWidths, PercentilesInterpolateBetweenSamples) {
    const LineWidthStats s = summarizeLineWidths({4.0f, 1.0f, 3.0f, 2.0f, 5.0f}, 2);
    EXPECT_EQ(s.count, 5u);
    EXPECT_EQ(s.rejected, 2u);
    EXPECT_DOUBLE_EQ(s.median, 3.0);
    EXPECT_NEAR(s.p5, 1.2, 1e-6);   // 0.05 * 4 = 0.2 of the way from the first to the second
    EXPECT_NEAR(s.p95, 4.8, 1e-6);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_EQ(s.samples, (std::vector<float>{1.0f, 2.0f, 3.0f, 4.0f, 5.0f}));
}

TEST(LineWidths, AFramebufferIsMeasuredOneKindAtATime) {
    // An outline 2 pixels wide and a crease 6 wide, far apart; the N.V line a binary band of 4.
    const int w = 200, h = 120;
    Framebuffer fb(w, h, true);
    const std::vector<float> outline = boxFilteredBand(w, h, straightLine(10.0, 100.2, 30.4), 2.0);
    const std::vector<float> crease = boxFilteredBand(w, h, straightLine(-8.0, 100.6, 85.1), 6.0);
    fb.lineStrength.assign(std::size_t(w) * h, 0.0f);
    fb.lineKind.assign(std::size_t(w) * h, kLineNone);
    for (std::size_t i = 0; i < fb.lineStrength.size(); ++i) {
        if (outline[i] > 0.0f) fb.lineStrength[i] = outline[i], fb.lineKind[i] = kLineOutline;
        if (crease[i] > 0.0f) fb.lineStrength[i] = crease[i], fb.lineKind[i] = kLineCrease;
    }
    const std::vector<float> nv = binaryBand(w, h, straightLine(80.0, 150.3, 60.0), 4.0);
    for (std::size_t i = 0; i < nv.size(); ++i) fb.records[i].silhouette = nv[i] > 0.0f;

    EXPECT_NEAR(measureLineWidths(fb, kLineOutline).median, 2.0, 0.1);
    EXPECT_NEAR(measureLineWidths(fb, kLineCrease).median, 6.0, 0.1);
    EXPECT_EQ(measureLineWidths(fb, kLineDepth).count, 0u);
    EXPECT_NEAR(measureSilhouetteWidths(fb).median, 4.0, 0.3);

    const LineWidthReport all = measureAllLineWidths(fb);
    EXPECT_EQ(std::string(lineWidthSeriesName(0)), "silhouette");
    EXPECT_EQ(std::string(lineWidthSeriesName(2)), "crease");
    EXPECT_NEAR(all[0].median, 4.0, 0.3);
    EXPECT_NEAR(all[1].median, 2.0, 0.1);
    EXPECT_NEAR(all[2].median, 6.0, 0.1);
    EXPECT_EQ(all[3].count, 0u);
    EXPECT_EQ(all[4].count, 0u);
}

TEST(LineWidths, WithoutLinesOrRecordsTheFramebufferHasNothingToMeasure) {
    const Framebuffer noRecords(32, 32, false);
    EXPECT_EQ(measureLineWidths(noRecords, kLineOutline).count, 0u);
    EXPECT_THROW(measureSilhouetteWidths(noRecords), Error);
    const LineWidthReport all = measureAllLineWidths(noRecords);
    for (const LineWidthStats& s : all) EXPECT_EQ(s.count, 0u);
}

namespace {

// The N.V <= t band of a sphere of radius r seen from distance d on its axis, in pixels of an image
// `height` pixels high with vertical field of view fovy: a ring, from the silhouette (cos of the
// angle from the axis = r/d) inward to where N.V = t. At angle theta from the axis a point's
// N.V = (d cos theta - r) / |eye - point| and it is seen at tan(alpha) = r sin theta / (d - r cos theta).
double sphereSilhouetteBand(double r, double d, double t, double fovyDegrees, int height) {
    auto facing = [&](double c) { return (d * c - r) / std::sqrt(r * r + d * d - 2.0 * r * d * c); };
    double lo = r / d, hi = 1.0;  // facing rises from 0 at the silhouette to 1 on the axis
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (facing(mid) < t ? lo : hi) = mid;
    }
    auto tanAlpha = [&](double c) { return r * std::sqrt(1.0 - c * c) / (d - r * c); };
    const double focal = 0.5 * height / std::tan(0.5 * fovyDegrees * kPi / 180.0);
    return focal * (tanAlpha(r / d) - tanAlpha(lo));
}

}  // namespace

TEST(LineWidths, TheSeedsLineOnASphereIsAsWideAsItsAnalyticBand) {
    // A finely tessellated sphere, camera on its axis: the traced N.V mask is a ring whose width
    // follows from the geometry alone: 2.0 pixels at 300x300, 4.0 at 600x600.
    for (int size : {300, 600}) {
        Scene scene = celray::testing::sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 384, 192), size, size);
        scene.camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
        scene.camera.target = glm::vec3(0.0f);
        const double expected = sphereSilhouetteBand(1.0, 4.0, scene.toon.silhouetteThreshold, scene.camera.fovy, size);
        const LineWidthStats s = measureSilhouetteWidths(celray::testing::renderScene(scene));
        EXPECT_GT(s.count, 500u) << size;
        EXPECT_NEAR(s.median, expected, 0.3) << size << " px: the band is " << expected;
        EXPECT_NEAR(s.p95, expected, 0.6) << size;
    }
}
