// The comparison's per-pixel rules and metrics on hand-made inputs, where the right answer is known.
#include <cmath>

#include <gtest/gtest.h>

#include "tracer/compare/base64.hpp"
#include "tracer/compare/diff_images.hpp"
#include "tests/compare/pixel_analysis_case.hpp"
#include "tracer/compare/pixel_analysis.hpp"
#include <celray/error.hpp>

using namespace celray;

using Case = celray::testing::Case;

TEST(PixelAnalysis, IdenticalImagesHaveInfinitePsnrAndPerfectScores) {
    const Case c(4, 3);
    const PixelAnalysis a = c.run();
    EXPECT_EQ(a.metrics.identical, 12u);
    EXPECT_EQ(a.metrics.withinOneLevel, 12u);
    EXPECT_EQ(a.metrics.maxAbsDiff, 0);
    EXPECT_TRUE(std::isinf(a.metrics.psnr));
    EXPECT_DOUBLE_EQ(a.metrics.coverageIoU, 1.0);
    EXPECT_EQ(a.metrics.bandConfusion[int(BandCategory::Mid)][int(BandCategory::Mid)], 12u);
    EXPECT_EQ(a.metrics.unexplained(), 0u);
}

TEST(PixelAnalysis, OneLevelIsRoundingTwoLevelsIsNot) {
    Case c(3, 3);
    c.setRaster(1, 1, 129);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Rounding);
    c.setRaster(1, 1, 130);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    AnalysisSettings loose;
    loose.tolerance = 2;
    EXPECT_EQ(c.classAt(1, 1, loose), PixelClass::Rounding);
    const PixelAnalysis a = c.run();
    EXPECT_EQ(a.metrics.maxAbsDiff, 2);
    EXPECT_EQ(a.metrics.withinOneLevel, 8u);
    // MSE = 3 channels * 2^2 / 27 values
    EXPECT_NEAR(a.metrics.psnr, 10.0 * std::log10(255.0 * 255.0 / (12.0 / 27.0)), 1e-9);
    EXPECT_NEAR(a.metrics.meanAbsDiff, 6.0 / 27.0, 1e-12);
}

TEST(PixelAnalysis, AnObjectEdgeShiftedBelowAPixelIsACoverageEdge) {
    // Column 0 is background in both images; at (1, 1) the tracer sees the object and the raster
    // background: each side's surface is next to the pixel in the other image.
    Case c(4, 3);
    for (int y = 0; y < 3; ++y) {
        c.traceBackground(0, y);
        c.rasterBackground(0, y);
        c.setRaster(0, y, 10);
        c.setTrace(0, y, 10);
    }
    c.rasterBackground(1, 1);
    c.setRaster(1, 1, 10);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::CoverageEdge);
    const PixelAnalysis a = c.run();
    EXPECT_EQ(a.metrics.coveredTrace, 9u);
    EXPECT_EQ(a.metrics.coveredRaster, 8u);
    EXPECT_NEAR(a.metrics.coverageIoU, 8.0 / 9.0, 1e-12);
    EXPECT_EQ(a.metrics.bandConfusion[int(BandCategory::Background)][int(BandCategory::Mid)], 1u);
}

TEST(PixelAnalysis, ADifferentObjectWithNoEdgeNearbyIsUnexplained) {
    // The raster shows object 1 everywhere, well in front of the tracer's object 0: no edge moved,
    // the depth buffer tells them apart, the pictures differ.
    Case c(3, 3);
    std::fill(c.probe.object.begin(), c.probe.object.end(), 1u);
    std::fill(c.probe.depth.begin(), c.probe.depth.end(), 0.4f);
    c.setRaster(1, 1, 40);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    // ...even if one side has the other's object next to the pixel: both must.
    c.records[c.at(0, 0)].object = 1;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    c.probe.object[c.at(2, 2)] = 0;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::CoverageEdge);
}

TEST(PixelAnalysis, AnotherTriangleIsACoverageEdgeOnlyWhereTheTrianglesTouch) {
    // A strip: triangles 0 and 1 share an edge, triangle 2 is elsewhere; 3 is a copy of 1's
    // corners with their own vertices, as a mesh with split normals has along a crease.
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {5, 5, 0}, {6, 5, 0}, {5, 6, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.triangles = {{0, 1, 2}, {1, 3, 2}, {4, 5, 6}, {7, 9, 8}};
    const std::vector<const TriangleMesh*> meshes = {&mesh};
    Case c(3, 3);
    c.setRaster(1, 1, 60);
    for (std::uint32_t other : {1u, 3u}) {
        c.probe.primitive[c.at(1, 1)] = other;
        EXPECT_EQ(c.analyze(meshes).classes[c.at(1, 1)], PixelClass::CoverageEdge) << other;
    }
    c.probe.primitive[c.at(1, 1)] = 2;
    c.probe.depth[c.at(1, 1)] = 0.45f;  // elsewhere on the mesh, at another depth
    EXPECT_EQ(c.analyze(meshes).classes[c.at(1, 1)], PixelClass::Unexplained);
    // Without the mesh, or for triangles that do not touch, both sides must see the other's triangle nearby.
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
    c.records[c.at(2, 1)].primitive = 2;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::CoverageEdge);
    EXPECT_EQ(c.analyze(meshes).classes[c.at(1, 1)], PixelClass::CoverageEdge);
}

// A mirror's or glass's bounces gave part of the traced colour; the raster draws the toon colour.
// Before shadow: what the mirror shows is not the raster's point at all.
TEST(PixelAnalysis, ReflectedTracedPixelsAreMirrorGlass) {
    Case c(3, 3);
    c.records[c.at(1, 1)].reflected = true;
    c.setTrace(1, 1, 40);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::MirrorGlass);
    EXPECT_STREQ(pixelClassInfo(PixelClass::MirrorGlass).key, "mirror_glass");
    c.records[c.at(1, 1)].reflected = false;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Unexplained);
}

TEST(PixelAnalysis, ShadowedTracedPixelsAreShadow) {
    Case c(3, 3);
    c.records[c.at(1, 1)].shadowed = true;
    c.records[c.at(1, 1)].intensity = 0.0f;
    c.setTrace(1, 1, 40);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Shadow);
}

// The tracer's stepped ambient occlusion (toon.ao) darkened the point; the raster traces none.
// After shadow (a shadowed point is that first), before the boundaries.
TEST(PixelAnalysis, OccludedTracedPixelsAreAmbientOcclusion) {
    Case c(3, 3);
    c.records[c.at(1, 1)].occluded = true;
    c.setTrace(1, 1, 40);
    EXPECT_EQ(c.classAt(1, 1), PixelClass::AmbientOcclusion);
    EXPECT_STREQ(pixelClassInfo(PixelClass::AmbientOcclusion).label, "ambient occlusion (trace only)");
    c.records[c.at(1, 1)].shadowed = true;
    EXPECT_EQ(c.classAt(1, 1), PixelClass::Shadow);
}

TEST(PixelAnalysis, DifferingPixelsUnderATracedLineAreLine) {
    // The raster version draws no feature lines: a traced line over the shading is "line", never
    // "unexplained", however dark, and however little of the pixel it covers.
    Case c(4, 3);
    std::vector<float> strength(c.records.size(), 0.0f);
    strength[c.at(1, 1)] = 1.0f;
    strength[c.at(2, 1)] = 0.05f;
    c.setTrace(1, 1, 0);
    c.setTrace(2, 1, 120);
    c.setTrace(3, 1, 60);  // a difference with no line over it stays unexplained
    const PixelAnalysis a = analyzePixels(c.raster, c.probe, c.trace, c.records, AnalysisSettings{}, {}, strength);
    EXPECT_EQ(a.classes[c.at(1, 1)], PixelClass::Line);
    EXPECT_EQ(a.classes[c.at(2, 1)], PixelClass::Line);
    EXPECT_EQ(a.classes[c.at(3, 1)], PixelClass::Unexplained);
    EXPECT_EQ(a.metrics.count(PixelClass::Line), 2u);
    EXPECT_EQ(a.metrics.unexplained(), 1u);
    // Without the line planes the same pixels are unexplained.
    EXPECT_EQ(c.run().metrics.unexplained(), 3u);
}

TEST(PixelAnalysis, LineComesAfterTheGeometryClassesAndBeforeShadow) {
    Case c(3, 3);
    std::vector<float> strength(c.records.size(), 1.0f);
    // Identical and rounding pixels under a line stay what they are.
    c.setTrace(0, 0, 129);
    // A shadowed pixel under a line is a line: its colour is the line's.
    c.records[c.at(1, 1)].shadowed = true;
    c.setTrace(1, 1, 0);
    // An object edge that moved by less than a pixel is a coverage edge first.
    c.traceBackground(2, 2);
    c.rasterBackground(2, 1);
    c.setTrace(2, 2, 0);
    const PixelAnalysis a = analyzePixels(c.raster, c.probe, c.trace, c.records, AnalysisSettings{}, {}, strength);
    EXPECT_EQ(a.classes[c.at(0, 1)], PixelClass::Identical);
    EXPECT_EQ(a.classes[c.at(0, 0)], PixelClass::Rounding);
    EXPECT_EQ(a.classes[c.at(1, 1)], PixelClass::Line);
    EXPECT_EQ(a.classes[c.at(2, 2)], PixelClass::CoverageEdge);
    EXPECT_LT(int(PixelClass::DepthPrecision), int(PixelClass::Line));
    EXPECT_LT(int(PixelClass::Line), int(PixelClass::Shadow));
    EXPECT_STREQ(pixelClassInfo(PixelClass::Line).key, "line");
    EXPECT_THROW(analyzePixels(c.raster, c.probe, c.trace, c.records, AnalysisSettings{}, {}, std::vector<float>(4, 0.0f)), Error);
}

TEST(PixelAnalysis, SilhouetteAndBandBoundariesUseEachSidesThresholds) {
    // One pixel: no neighbours, so the boundaries are exactly epsilon wide.
    Case c(1, 1);
    c.setRaster(0, 0, 0);
    c.records[0].facing = 0.2f + 5e-4f;
    EXPECT_EQ(c.classAt(0, 0), PixelClass::SilhouetteBoundary);
    c.records[0].facing = 0.8f;
    c.probe.facing[0] = 0.2f - 5e-4f;
    EXPECT_EQ(c.classAt(0, 0), PixelClass::SilhouetteBoundary);
    c.probe.facing[0] = 0.8f;

    c.probe.intensity[0] = 0.97f + 9e-4f;
    EXPECT_EQ(c.classAt(0, 0), PixelClass::BandBoundary);
    c.probe.intensity[0] = 0.5f;
    c.records[0].intensity = 0.2f - 9e-4f;
    EXPECT_EQ(c.classAt(0, 0), PixelClass::BandBoundary);
    c.records[0].intensity = 0.2f - 2e-3f;
    EXPECT_EQ(c.classAt(0, 0), PixelClass::Unexplained);
    AnalysisSettings wide;
    wide.bandEpsilon = 3e-3f;
    EXPECT_EQ(c.classAt(0, 0, wide), PixelClass::BandBoundary);

    // The raster side measured against its own threshold: 0.25 there.
    AnalysisSettings settings;
    settings.rasterToon.bandThreshold = 0.25f;
    c.records[0].intensity = 0.5f;
    c.probe.intensity[0] = 0.2502f;
    EXPECT_EQ(c.classAt(0, 0, settings), PixelClass::BandBoundary);
    EXPECT_EQ(c.classAt(0, 0), PixelClass::Unexplained);
}

TEST(PixelAnalysis, WhereTheValueChangesFastTheBoundaryWidensByHalfAStep) {
    // Intensity falls by 0.1 per pixel to the right: a threshold 0.03 away is inside half a pixel.
    Case c(3, 1);
    for (int x = 0; x < 3; ++x) c.records[c.at(x, 0)].intensity = 0.23f - 0.1f * float(x - 1);
    c.setRaster(1, 0, 60);
    EXPECT_EQ(c.classAt(1, 0), PixelClass::BandBoundary);  // |0.23 - 0.2| = 0.03 <= 0.001 + 0.05
    c.records[c.at(1, 0)].intensity = 0.26f;               // now the step to a neighbour is 0.01
    c.records[c.at(0, 0)].intensity = 0.27f;
    c.records[c.at(2, 0)].intensity = 0.25f;
    EXPECT_EQ(c.classAt(1, 0), PixelClass::Unexplained);    // 0.06 > 0.001 + 0.005
}

TEST(PixelAnalysis, SilhouetteLineIouComesFromBlackCoveredPixels) {
    Case c(4, 1);
    c.setTrace(0, 0, 0);
    c.setTrace(1, 0, 0);
    c.setRaster(1, 0, 0);
    c.setRaster(2, 0, 0);
    c.traceBackground(3, 0);
    c.rasterBackground(3, 0);
    c.setTrace(3, 0, 0);  // black background is not a line
    c.setRaster(3, 0, 0);
    const PixelAnalysis a = c.run();
    EXPECT_EQ(a.metrics.lineTrace, 2u);
    EXPECT_EQ(a.metrics.lineRaster, 2u);
    EXPECT_EQ(a.metrics.lineBoth, 1u);
    EXPECT_NEAR(a.metrics.silhouetteIoU, 1.0 / 3.0, 1e-12);
}

TEST(PixelAnalysis, MismatchedInputsAreAnError) {
    Case c(3, 3);
    c.records.pop_back();
    EXPECT_THROW(c.run(), Error);
    Case d(3, 3);
    d.raster.width = 2;
    EXPECT_THROW(d.run(), Error);
}

TEST(PixelAnalysis, DiffImageDimsIdenticalPixelsAndColoursTheRest) {
    Case c(2, 1);
    c.setRaster(1, 0, 200);
    const PixelAnalysis a = c.run();
    const Image8 diff = makeDiffImage(c.trace, a.classes);
    EXPECT_EQ(diff.at(0, 0)[0], 128 / 4);
    const auto& red = pixelClassInfo(PixelClass::Unexplained).color;
    EXPECT_EQ(diff.at(1, 0)[0], red[0]);
    EXPECT_EQ(diff.at(1, 0)[1], red[1]);
    const Image8 side = makeSideBySide(c.raster, c.trace, diff);
    EXPECT_EQ(side.height, labelStripHeight(2) + 1);
    EXPECT_GT(side.width, 6);
    EXPECT_EQ(side.at(1, labelStripHeight(2))[0], 200);
}

TEST(PixelAnalysis, Base64MatchesRfc4648Vectors) {
    auto enc = [](const std::string& s) { return base64Encode(std::vector<std::uint8_t>(s.begin(), s.end())); };
    EXPECT_EQ(enc(""), "");
    EXPECT_EQ(enc("f"), "Zg==");
    EXPECT_EQ(enc("fo"), "Zm8=");
    EXPECT_EQ(enc("foo"), "Zm9v");
    EXPECT_EQ(enc("foob"), "Zm9vYg==");
    EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
    EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
    EXPECT_EQ(base64Encode({0xff, 0xfe, 0x00}), "//4A");
}

TEST(PixelAnalysis, EveryClassHasItsOwnKeyAndColour) {
    EXPECT_STREQ(pixelClassInfo(PixelClass::DepthPrecision).key, "depth_precision");
    for (int a = 0; a < kPixelClassCount; ++a)
        for (int b = a + 1; b < kPixelClassCount; ++b) {
            EXPECT_STRNE(pixelClassInfo(PixelClass(a)).key, pixelClassInfo(PixelClass(b)).key);
            EXPECT_NE(pixelClassInfo(PixelClass(a)).color, pixelClassInfo(PixelClass(b)).color) << a << " " << b;
        }
}
