// The memory estimate counts the mesh topology the line pass keeps: the welded adjacency once a
// style draws creases or contours, and the joined edges once it draws contours, for each distinct
// mesh once however many objects share it. The count is an upper bound of what is really kept,
// and a scene that fits without it is refused under a limit it no longer fits.
#include <memory>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

#include "toon/mesh/repair/joined_edges.hpp"
#include "toon/mesh/repair/triangle_adjacency.hpp"

using namespace celray;

namespace {

// One sphere mesh shared by `objects` objects side by side, lines of these kinds.
Scene sharedSpheres(const std::shared_ptr<TriangleMesh>& mesh, int objects, std::uint8_t kinds) {
    Scene scene;
    scene.source = "spheres";
    scene.image.width = 160;
    scene.image.height = 90;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 30.0f);
    for (int i = 0; i < objects; ++i) {
        SceneObject object;
        object.mesh = mesh;
        object.model = glm::translate(glm::mat4(1.0f), glm::vec3(2.5f * float(i) - 12.0f, 0.0f, 0.0f));
        scene.objects.push_back(object);
    }
    scene.lines.enabled = kinds != 0;
    scene.lines.kinds = kinds;
    return scene;
}

std::size_t keptBytes(const TriangleMesh& mesh, bool contour) {
    const TriangleAdjacency adjacency = triangleAdjacency(mesh);
    std::size_t bytes = adjacency.across.size() * sizeof(adjacency.across[0]) + adjacency.smoothAcross.size();
    if (!contour) return bytes;
    const JoinedEdges joined = joinedEdges(mesh, adjacency);
    return bytes + joined.edges.size() * sizeof(JoinedEdge) + joined.order.size() * sizeof(std::uint32_t) +
           joined.clusters.size() * sizeof(JoinedEdgeCluster) + joined.faceNormals.size() * sizeof(glm::vec3);
}

}  // namespace

TEST(LineTopologyMemory, TheEstimateCountsEachMeshsTopologyOnceAndBoundsWhatIsKept) {
    const auto mesh = std::make_shared<TriangleMesh>(makeSphereWithTriangles(200000));
    const double outline = double(traceMemoryEstimate(sharedSpheres(mesh, 11, kLineOutline)));
    const double crease = double(traceMemoryEstimate(sharedSpheres(mesh, 11, kLineOutline | kLineCrease)));
    const double contour = double(traceMemoryEstimate(sharedSpheres(mesh, 11, kLineOutline | kLineContour)));
    const double one = double(traceMemoryEstimate(sharedSpheres(mesh, 1, kLineOutline | kLineContour))) -
                       double(traceMemoryEstimate(sharedSpheres(mesh, 1, kLineOutline)));
    // Once per mesh: eleven objects sharing it add what one does.
    EXPECT_NEAR(contour - outline, one, 1.0);
    // Creases keep the adjacency, contours the joined edges as well; an upper bound of both.
    EXPECT_GE(crease - outline, double(keptBytes(*mesh, false)));
    EXPECT_LT(crease - outline, 1.2 * double(keptBytes(*mesh, false)));
    EXPECT_GE(contour - outline, double(keptBytes(*mesh, true)));
    EXPECT_LT(contour - outline, 1.6 * double(keptBytes(*mesh, true)));
}

TEST(LineTopologyMemory, ASceneThatFitsWithoutContoursIsRefusedWithThem) {
    const auto mesh = std::make_shared<TriangleMesh>(makeSphereWithTriangles(200000));
    BuildOptions build;
    build.memoryLimit = traceMemoryEstimate(sharedSpheres(mesh, 1, kLineOutline)) + 1000;
    EXPECT_NO_THROW(TraceScene(sharedSpheres(mesh, 1, kLineOutline), build));
    EXPECT_THROW(TraceScene(sharedSpheres(mesh, 1, kLineOutline | kLineContour), build), Error);
    // Built without them, a render that turns contours on is refused before anything is kept.
    const TraceScene traced(sharedSpheres(mesh, 1, kLineOutline), build);
    try {
        render(sharedSpheres(mesh, 1, kLineOutline | kLineContour), traced);
        FAIL() << "a render past the memory limit ran";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("the meshes' topology for crease and contour lines"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}
