// The feature-line pass reaches one welded adjacency per traced mesh (TraceScene::Impl::adjacency,
// LineFeatures::adjacency): made only for an object whose enabled style draws crease (or contour)
// lines, the same one for every render of the scene and every object that shares the mesh, and
// welded by position (a cube whose faces have their own vertices is still closed).
#include <gtest/gtest.h>

#include "tests/tracer/line_scenes.hpp"
#include "tracer/embree/bvh/embree_impl.hpp"
#include "tracer/embree/lines/line_features.hpp"

using namespace celray;
using namespace celray::testing;

TEST(LineAdjacency, OnePerTracedMeshOnlyWhereAStyleNeedsIt) {
    Scene scene = lineScene({makeCube(0.5f), makeSphere(glm::vec3(0.0f), 0.4f, 16, 8)}, 64, 48, glm::vec3(2.0f, 2.5f, 3.5f), 2.0f);
    scene.objects.push_back(scene.objects[0]);  // a third object sharing the cube's mesh
    scene.objects[1].lines = scene.lines;
    scene.objects[1].lines->kinds = kLineOutline;  // draws neither crease nor contour
    const TraceScene traced(scene);
    const RayCamera camera(scene.camera, scene.image.width, scene.image.height);
    const LineFeatures first(scene, TraceSceneAccess::impl(traced), camera, scene.image.height);
    const LineFeatures second(scene, TraceSceneAccess::impl(traced), camera, scene.image.height);
    ASSERT_NE(first.adjacency(0), nullptr);
    EXPECT_EQ(first.adjacency(1), nullptr);
    EXPECT_EQ(first.adjacency(2), first.adjacency(0));   // one mesh, one adjacency
    EXPECT_EQ(second.adjacency(0), first.adjacency(0));  // kept for the next render
    const TriangleAdjacency& cube = *first.adjacency(0);
    ASSERT_EQ(cube.across.size(), scene.objects[0].mesh->triangleCount());
    for (const auto& edges : cube.across)
        for (const std::uint32_t u : edges) EXPECT_NE(u, kNoTriangle);  // closed once welded

    scene.lines.enabled = false;
    for (SceneObject& object : scene.objects) object.lines.reset();
    const LineFeatures off(scene, TraceSceneAccess::impl(traced), camera, scene.image.height);
    EXPECT_EQ(off.adjacency(0), nullptr);
}
