// The feature lines' width targets, measured across the lines as the comparison report measures
// them: within 0.25 px of the style's width at the median and 0.5 px at the 5th and 95th
// percentiles, for 1, 2, 4 and 8 px, on a sphere, a cube and a torus seen near and far. And a
// scene with lines compares with the raster version with every line pixel explained.
#include <gtest/gtest.h>

#include <celray/compare.hpp>
#include "tests/tracer/line_scenes.hpp"
#include "tracer/compare/line_widths.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

struct Shape {
    const char* name;
    TriangleMesh mesh;
};

}  // namespace

TEST(LineWidthTargets, OutlineAndCreaseWidthsMatchTheStyleNearAndFar) {
    const std::vector<Shape> shapes = {{"sphere", makeSphere(glm::vec3(0.0f), 1.0f, 128, 64)},
                                       {"cube", makeCube(0.8f)},
                                       {"torus", makeTorus(glm::vec3(0.0f), 0.8f, 0.3f, 128, 64)}};
    for (const Shape& shape : shapes) {
        for (const float distance : {3.5f, 7.0f}) {
            for (const float width : {1.0f, 2.0f, 4.0f, 8.0f}) {
                const glm::vec3 eye = glm::normalize(glm::vec3(0.45f, 0.6f, 1.0f)) * distance;
                const Scene scene = lineScene({shape.mesh}, 480, 480, eye, width);
                const LineWidthStats stats = measureLineWidths(renderLines(scene), kLineAllKinds);
                const std::string what = std::string(shape.name) + " at " + std::to_string(distance) + ", width " + std::to_string(width);
                ASSERT_GT(stats.count, 50u) << what;
                std::printf("%s: median %.3f p5 %.3f p95 %.3f count %zu\n", what.c_str(), stats.median, stats.p5, stats.p95, stats.count);
                EXPECT_NEAR(stats.median, width, 0.25) << what;
                EXPECT_NEAR(stats.p95, width, 0.5) << what;
                EXPECT_NEAR(stats.p5, width, 0.5) << what;
            }
        }
    }
}

TEST(LineWidthTargets, ASceneWithLinesComparesWithEveryLinePixelExplained) {
    Scene scene = lineScene({makeCube(0.7f), makeSphere(glm::vec3(1.5f, 0, 0), 0.6f, 64, 32)}, 240, 160, glm::vec3(2.0f, 2.5f, 6.0f), 2.0f);
    scene.toon.silhouetteLine = true;
    const CompareResult result = compare(scene);
    EXPECT_EQ(result.unexplained, 0u);
    EXPECT_GT(result.analysis.metrics.count(PixelClass::Line), 300u);
    EXPECT_GT(result.lineWidths[1].count, 0u);
}
