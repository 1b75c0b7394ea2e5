// The feature-line pass's quick test (tracer/embree/lines/line_row_surfaces.hpp) against its exact one
// (LineFeatures::fromHit and classify) on every pair of neighbouring pixel centres that see two
// triangles of one object: it never rules out a pair the exact test finds a line between, even
// with thresholds chosen to put many pairs near them, and on a finely tessellated sphere it rules
// out nearly every pair (which is what makes the pass cheap there).
#include <gtest/gtest.h>

#include "tests/tracer/line_scenes.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/line_features.hpp"
#include "tracer/embree/lines/line_row_surfaces.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

struct PairCounts {
    std::size_t pairs = 0, lines = 0, ruledOut = 0, missed = 0;
};

PairCounts checkPairs(const Scene& scene) {
    const int w = scene.image.width, h = scene.image.height;
    const TraceScene traced(scene);
    const RayCamera camera(scene.camera, w, h);
    const LineFeatures features(scene, TraceSceneAccess::impl(traced), camera, h);
    EXPECT_TRUE(camera.unprojects());
    std::vector<LineHit> hits(std::size_t(w) * std::size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) hits[std::size_t(y) * std::size_t(w) + std::size_t(x)] = features.traceHit(x + 0.5, y + 0.5);
    std::vector<double> windowX;
    for (int x = 0; x < w; ++x) windowX.push_back(x + 0.5);
    auto rayRow = [&](int y) { return camera.row(h - (y + 0.5)); };  // as the pass's rows
    const GridColumns columns(rayRow(0), windowX);
    RowSurfaces current(w), below(w);
    PairCounts counts;
    for (int y = 0; y < h; ++y) {
        const RayCamera::Row row = rayRow(y), rowBelow = rayRow(std::min(y + 1, h - 1));
        current.compute(&hits[std::size_t(y) * std::size_t(w)], row, columns, features);
        if (y + 1 < h) below.compute(&hits[std::size_t(y + 1) * std::size_t(w)], rowBelow, columns, features);
        for (int x = 0; x < w; ++x) {
            const LineHit& a = hits[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            for (int side = 0; side < 2; ++side) {
                const int bx = side == 0 ? x + 1 : x, by = side == 0 ? y : y + 1;
                if (bx >= w || by >= h) continue;
                const LineHit& b = hits[std::size_t(by) * std::size_t(w) + std::size_t(bx)];
                if (a.object == kNoHit || a.object != b.object || a.primitive == b.primitive) continue;
                if (!features.needsSurfaces(a.object, a.object)) continue;
                const LineSample sa = features.fromHit(a, x + 0.5, y + 0.5, &row);
                const LineSample sb = features.fromHit(b, bx + 0.5, by + 0.5, side == 0 ? &row : &rowBelow);
                const bool line = bool(features.classify(sa, sb));
                const bool maybe = current.mayHaveLine(x, side == 0 ? current : below, bx, a.object, features);
                ++counts.pairs;
                counts.lines += line;
                counts.ruledOut += !maybe;
                counts.missed += line && !maybe;
            }
        }
    }
    return counts;
}

}  // namespace

TEST(LineRowSurfaces, NeverRulesOutALineTheExactTestFinds) {
    TriangleMesh halves = makeSphere(glm::vec3(0.0f), 1.0f, 96, 48);
    halves.materialSlots.resize(halves.triangles.size());
    for (std::size_t t = 0; t < halves.materialSlots.size(); ++t) halves.materialSlots[t] = t < halves.materialSlots.size() / 2 ? 0u : 1u;
    struct Case {
        const char* name;
        Scene scene;
    };
    std::vector<Case> cases;
    cases.push_back({"cube", lineScene({makeCube(0.8f)}, 160, 120, glm::vec3(2.0f, 2.5f, 3.5f), 2.0f)});
    cases.push_back({"sphere and torus, one object",
                     lineScene({mergeMeshes(makeSphere(glm::vec3(0.4f, 0, 0), 0.6f, 48, 24), makeTorus(glm::vec3(-0.4f, 0, 0), 0.6f, 0.2f, 48, 24))},
                               160, 120, glm::vec3(0.5f, 1.0f, 3.0f), 2.0f)});
    cases.push_back({"two materials", lineScene({halves}, 160, 120, glm::vec3(0.3f, 0.4f, 3.5f), 2.0f)});
    // Thresholds that put many pairs close to them: a crease between nearly every two faces of a
    // coarse sphere, and a depth jump a hair above a torus's own slope.
    Scene creases = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 24, 12)}, 160, 120, glm::vec3(0.0f, 0.5f, 3.5f), 2.0f);
    creases.lines.creaseAngle = 8.0f;
    cases.push_back({"crease angle near the faces' angles", creases});
    Scene depth = lineScene({makeTorus(glm::vec3(0.0f), 0.8f, 0.3f, 64, 32)}, 160, 120, glm::vec3(0.2f, 2.5f, 1.5f), 2.0f);
    depth.lines.depthThreshold = 0.002f;
    cases.push_back({"small depth threshold", depth});
    for (const Case& c : cases) {
        const PairCounts counts = checkPairs(c.scene);
        EXPECT_GT(counts.pairs, 100u) << c.name;
        EXPECT_GT(counts.lines, 10u) << c.name;
        EXPECT_EQ(counts.missed, 0u) << c.name << ": " << counts.lines << " lines among " << counts.pairs << " pairs";
    }
}

TEST(LineRowSurfaces, RulesOutNearlyEveryPairOnAFinelyTessellatedSphere) {
    const Scene scene = lineScene({makeSphere(glm::vec3(0.0f), 1.0f, 512, 256)}, 320, 240, glm::vec3(0.4f, 0.5f, 3.5f), 2.0f);
    const PairCounts counts = checkPairs(scene);
    EXPECT_GT(counts.pairs, 20000u);
    EXPECT_EQ(counts.missed, 0u);
    EXPECT_GT(double(counts.ruledOut), 0.99 * double(counts.pairs)) << counts.ruledOut << " of " << counts.pairs;
}
