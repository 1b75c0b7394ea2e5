// The comparison's depth rules on hand-made inputs: two surfaces within the depth buffer's
// resolution are depth precision, only with a surface on both sides and after a coverage edge; the
// largest depth delta where both see one triangle; sub-pixel snapping on a steep surface.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/compare/pixel_analysis_case.hpp"
#include "tracer/compare/pixel_analysis.hpp"
#include <celray/error.hpp>

using namespace celray;
using Case = celray::testing::Case;

TEST(PixelAnalysis, TwoSurfacesWithinADepthUnitAreDepthPrecision) {
    // The raster sees object 1 everywhere, the tracer object 0, at the same depth: z-fighting.
    Case c(3, 3);
    std::fill(c.probe.object.begin(), c.probe.object.end(), 1u);
    c.setRaster(1, 1, 40);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::DepthPrecision);
    c.probe.depth[c.at(1, 1)] = 0.5f + kDepthUnit;  // one step of the 24-bit buffer apart
    EXPECT_EQ(c.classAt(1, 1), PixelClass::DepthPrecision);
    // Past the tolerance (one unit plus the float slack) the buffer orders them: a real disagreement.
    AnalysisSettings settings;
    c.probe.depth[c.at(1, 1)] = 0.5f + 1.5f * settings.depthTolerance;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    c.probe.depth[c.at(1, 1)] = 0.5f - 1.5f * settings.depthTolerance;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    settings.depthTolerance = 0.0f;  // a tolerance of zero still admits equal depths
    c.probe.depth[c.at(1, 1)] = 0.5f;
    EXPECT_EQ(c.classAt(1, 1, settings), PixelClass::DepthPrecision);

    // Another triangle of the same object, far from it on the mesh, at the same depth: also.
    Case d(3, 3);
    d.probe.primitive[d.at(1, 1)] = 7;
    d.setRaster(1, 1, 40);
    EXPECT_EQ(d.classAt(1, 1), PixelClass::DepthPrecision);
    // The same triangle on both sides is never depth precision, however equal the depths.
    d.probe.primitive[d.at(1, 1)] = 0;
    EXPECT_EQ(d.classAt(1, 1), PixelClass::Unexplained);
}

TEST(PixelAnalysis, DepthPrecisionNeedsASurfaceOnBothSidesAndComesAfterCoverageEdge) {
    // Background has no depth to compare: a surface at the far plane against background is not a tie.
    Case c(3, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
            c.rasterBackground(x, y);
            c.records[c.at(x, y)].depth = 1.0f;
        }
    c.setRaster(1, 1, 10);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);

    // Object 1 next to the pixel in both images: the edge moved, which is said first.
    Case e(3, 3);
    std::fill(e.probe.object.begin(), e.probe.object.end(), 1u);
    e.records[e.at(0, 0)].object = 1;
    e.probe.object[e.at(2, 2)] = 0;
    e.setRaster(1, 1, 40);
    EXPECT_EQ(e.classAt(1, 1), PixelClass::CoverageEdge);

    // Before shadow: the tracer's point is shadowed, but first it is another surface in a tie.
    Case f(3, 3);
    std::fill(f.probe.object.begin(), f.probe.object.end(), 1u);
    f.records[f.at(1, 1)].shadowed = true;
    f.setTrace(1, 1, 40);
    EXPECT_EQ(f.classAt(1, 1), PixelClass::DepthPrecision);
    const PixelAnalysis a = f.run();
    EXPECT_EQ(a.metrics.count(PixelClass::DepthPrecision), 1u);
    EXPECT_EQ(a.metrics.unexplained(), 0u);
}

TEST(PixelAnalysis, MaxDepthDeltaIsMeasuredWhereBothSeeTheSameTriangle) {
    Case c(2, 1);
    c.probe.depth[c.at(0, 0)] = 0.5f + 3.0f * kDepthUnit;
    c.probe.object[c.at(1, 0)] = 1;  // another surface: not evidence of agreement
    c.probe.depth[c.at(1, 0)] = 0.25f;
    EXPECT_FLOAT_EQ(c.run().metrics.maxDepthDelta, 3.0f * kDepthUnit);
    EXPECT_EQ(c.run().metrics.depthBeyondSlack, 0u);  // the float slack is 3 units
    c.probe.depth[c.at(0, 0)] = 0.5f + 5.0f * kDepthUnit;
    EXPECT_EQ(c.run().metrics.depthBeyondSlack, 1u);
}

TEST(PixelAnalysis, OnASteepSurfaceSubPixelSnappingWidensTheDepthBound) {
    // The traced depth changes by 2560 units a pixel to the right: vertex snapping to 1/256 pixel
    // may move the raster's by 10 units more than the fixed tolerance allows.
    Case c(3, 1);
    for (int x = 0; x < 3; ++x) c.records[c.at(x, 0)].depth = 0.5f + float(x - 1) * 2560.0f * kDepthUnit;
    std::fill(c.probe.object.begin(), c.probe.object.end(), 1u);
    c.setRaster(1, 0, 40);
    c.probe.depth[c.at(1, 0)] = 0.5f + 12.0f * kDepthUnit;  // 4 + 10 = 14 allowed
    EXPECT_EQ(c.classAt(1, 0), PixelClass::DepthPrecision);
    c.probe.depth[c.at(1, 0)] = 0.5f + 16.0f * kDepthUnit;
    EXPECT_EQ(c.classAt(1, 0), PixelClass::Unexplained);
}
