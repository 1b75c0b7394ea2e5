// The contour edges the line pass keeps (tracer/embree/lines/contour_edges.hpp): only edges that
// cross a segment between two neighbouring grid points, of objects whose image holds a grid line
// and lies on the image. Held to the list of every contour edge, segment by segment of the grid
// (at one and at two points per pixel): each crossing test gives the same answer, place, owner and
// rays from the kept edges as from all of them, and wherever it finds one the pass's cheap
// near() test lets it ask. The scene has instances of several sizes: tiny ones far away
// (between grid points), ones cut by the image's border and ones off it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include <celray/trace.hpp>
#include "tests/tracer/line_scenes.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/contour_edges.hpp"
#include "tracer/embree/lines/line_features.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

Scene spheresNearAndFar() {
    const TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 1.0f, 24, 13);
    Scene scene = lineScene({sphere}, 240, 160, glm::vec3(0.0f, 6.0f, 14.0f), 2.0f);
    scene.objects.clear();
    auto shared = std::make_shared<TriangleMesh>(sphere);
    const int side = 30;
    for (int i = 0; i < side * side; ++i) {
        SceneObject object;
        object.mesh = shared;
        const float x = 2.5f * float(i % side - side / 2), z = -2.5f * float(i / side) + 6.0f;
        // Near ones large, far ones down to a fraction of a pixel; some turned and squashed.
        object.model = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, z));
        object.model = glm::rotate(object.model, 0.37f * float(i), glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
        object.model = glm::scale(object.model, glm::vec3(1.0f, 0.6f + 0.2f * float(i % 3), 1.0f));
        scene.objects.push_back(object);
    }
    scene.camera.far = 500.0f;
    scene.lines.kinds = kLineAllKinds;
    return scene;
}

}  // namespace

TEST(ContourEdges, TheKeptEdgesAnswerEveryGridSegmentAsAllEdgesDo) {
    const Scene scene = spheresNearAndFar();
    const int w = scene.image.width, h = scene.image.height;
    BuildOptions build;
    build.instancing = Instancing::Always;
    const TraceScene traced(scene, build);
    const RayCamera camera(scene.camera, w, h);
    const LineFeatures features(scene, TraceSceneAccess::impl(traced), camera, h);
    for (int quality : {1, 2}) {
        const ContourEdges kept(TraceSceneAccess::impl(traced), features, w, h, quality);
        const ContourEdges all(TraceSceneAccess::impl(traced), features, w, h, quality, true);
        // Most of the small objects' edges cross no segment at one point per pixel, fewer at two.
        EXPECT_LT(kept.size() * std::size_t(quality == 1 ? 2 : 1), all.size()) << "quality " << quality;
        EXPECT_GT(kept.size(), 100u);
        const int gw = w * quality, gh = h * quality;
        auto at = [&](int i, int j) { return glm::dvec2((i + 0.5) / quality, (j + 0.5) / quality); };
        std::vector<LineHit> hits(std::size_t(gw) * std::size_t(gh));
        for (int j = 0; j < gh; ++j)
            for (int i = 0; i < gw; ++i) hits[std::size_t(j) * std::size_t(gw) + std::size_t(i)] = features.traceHit(at(i, j).x, at(i, j).y);
        std::size_t segments = 0, found = 0, differ = 0, unasked = 0;
        for (int j = 0; j < gh; ++j)
            for (int i = 0; i < gw; ++i)
                for (int side = 0; side < 2; ++side) {
                    const int bi = side == 0 ? i + 1 : i, bj = side == 0 ? j : j + 1;
                    if (bi >= gw || bj >= gh) continue;
                    const LineHit& a = hits[std::size_t(j) * std::size_t(gw) + std::size_t(i)];
                    const LineHit& b = hits[std::size_t(bj) * std::size_t(gw) + std::size_t(bi)];
                    if (a.object == kNoHit && b.object == kNoHit) continue;
                    ++segments;
                    double tKept = -1.0, tAll = -1.0;
                    std::uint32_t ownerKept = kNoHit, ownerAll = kNoHit;
                    std::size_t raysKept = 0, raysAll = 0;
                    const bool inKept = kept.crossing(at(i, j), at(bi, bj), a, b, tKept, ownerKept, raysKept);
                    const bool inAll = all.crossing(at(i, j), at(bi, bj), a, b, tAll, ownerAll, raysAll);
                    found += inAll;
                    differ += inKept != inAll || std::memcmp(&tKept, &tAll, sizeof(double)) != 0 || ownerKept != ownerAll || raysKept != raysAll;
                    if (inAll && !(kept.near(at(i, j), a.object) || kept.near(at(i, j), b.object))) ++unasked;
                }
        EXPECT_GT(found, 200u) << "quality " << quality << ": of " << segments << " segments";
        EXPECT_EQ(differ, 0u) << "quality " << quality;
        EXPECT_EQ(unasked, 0u) << "quality " << quality;
        std::printf("quality %d: %zu of %zu edges kept, %zu of %zu segments cross one\n", quality, kept.size(), all.size(), found, segments);
    }
}
