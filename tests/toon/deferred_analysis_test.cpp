// The load that hands its geometry over before the normals and topology summary are made
// (MeshLoadOptions::deferAnalysis, SceneLoadOptions::onGeometryReady): once completed, the mesh,
// its stats and its warnings are those of the load that does everything at once, and the geometry
// handed over early is already the final geometry.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

template <typename T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameMesh(const LoadedMesh& a, const LoadedMesh& b, const std::string& what) {
    EXPECT_TRUE(sameBytes(a.mesh->positions, b.mesh->positions)) << what;
    EXPECT_TRUE(sameBytes(a.mesh->normals, b.mesh->normals)) << what;
    EXPECT_TRUE(sameBytes(a.mesh->triangles, b.mesh->triangles)) << what;
    EXPECT_EQ(a.warnings, b.warnings) << what;
    EXPECT_EQ(a.mesh->stats.closed, b.mesh->stats.closed) << what;
    EXPECT_EQ(a.mesh->stats.nonManifoldEdges, b.mesh->stats.nonManifoldEdges) << what;
    EXPECT_EQ(a.mesh->stats.normalsFromFile, b.mesh->stats.normalsFromFile) << what;
    EXPECT_EQ(a.mesh->stats.repairedNormals, b.mesh->stats.repairedNormals) << what;
    EXPECT_EQ(a.mesh->stats.droppedDegenerate, b.mesh->stats.droppedDegenerate) << what;
    EXPECT_EQ(a.mesh->stats.signedVolume, b.mesh->stats.signedVolume) << what;
}

// Files that exercise every warning the deferred part gives: computed and file normals, scaled
// file normals, a closed mesh wound inward, a non-manifold fin, and a zero-area triangle.
std::vector<std::string> writeMeshes(const TempDir& dir) {
    TriangleMesh sphere = makeSphereWithTriangles(20000);
    writePly(dir.file("normals.ply"), sphere, true);
    TriangleMesh scaled = sphere;
    for (glm::vec3& n : scaled.normals) n *= 2.0f;
    writePly(dir.file("scaled.ply"), scaled, true);
    TriangleMesh inward = sphere;
    for (glm::vec3& n : inward.normals) n = -n;
    writePly(dir.file("inward.ply"), inward, true);
    TriangleMesh bare = sphere;
    bare.normals.clear();
    const glm::uvec3 first = bare.triangles.front();
    bare.triangles.push_back(first);                             // doubled: its edges have three uses
    bare.triangles.push_back(glm::uvec3(first.x, first.y, first.y));  // a repeated corner: dropped
    writePly(dir.file("bare.ply"), bare, true);
    return {dir.file("normals.ply"), dir.file("scaled.ply"), dir.file("inward.ply"), dir.file("bare.ply")};
}

}  // namespace

TEST(DeferredAnalysis, CompletedMeshIsTheMeshLoadedAtOnce) {
    TempDir dir;
    for (const std::string& path : writeMeshes(dir)) {
        for (bool recompute : {false, true}) {
            MeshLoadOptions options;
            options.recomputeNormals = recompute;
            const LoadedMesh whole = loadMesh(path, options);
            options.deferAnalysis = true;
            LoadedMesh deferred = loadMesh(path, options);
            ASSERT_TRUE(bool(deferred.pendingAnalysis)) << path;
            EXPECT_TRUE(deferred.mesh->normals.empty()) << path;  // not made yet
            EXPECT_TRUE(sameBytes(deferred.mesh->positions, whole.mesh->positions)) << path;
            EXPECT_TRUE(sameBytes(deferred.mesh->triangles, whole.mesh->triangles)) << path;
            completeMeshAnalysis(deferred);
            EXPECT_FALSE(bool(deferred.pendingAnalysis)) << path;
            expectSameMesh(whole, deferred, path + (recompute ? " recomputed" : ""));
            completeMeshAnalysis(deferred);  // nothing left: a second call changes nothing
            expectSameMesh(whole, deferred, path + " completed twice");
        }
    }
    EXPECT_FALSE(loadMesh(dir.file("inward.ply")).warnings.empty());
}

TEST(DeferredAnalysis, WeldSmoothAndFlipAreDoneAtOnce) {
    TempDir dir;
    const std::string path = writeMeshes(dir).front();
    for (int which = 0; which < 3; ++which) {
        MeshLoadOptions options;
        options.weld = which == 0;
        if (which == 1) options.smoothAngle = 30.0f;
        options.flipNormals = which == 2;
        const LoadedMesh whole = loadMesh(path, options);
        options.deferAnalysis = true;
        const LoadedMesh deferred = loadMesh(path, options);
        EXPECT_FALSE(bool(deferred.pendingAnalysis)) << which;
        expectSameMesh(whole, deferred, "option " + std::to_string(which));
    }
}

TEST(DeferredAnalysis, SceneCallbackSeesTheFinalGeometryBeforeTheNormals) {
    TempDir dir;
    const std::vector<std::string> meshes = writeMeshes(dir);
    writeText(dir.file("scene.json"), "{\"objects\": [{\"mesh\": \"normals.ply\"}, {\"mesh\": \"bare.ply\", \"translate\": [3, 0, 0]},"
                                      " {\"mesh\": \"normals.ply\", \"translate\": [-3, 0, 0]}]}");
    for (const std::string& path : {dir.file("scene.json"), meshes.back()}) {
        const LoadedScene whole = loadSceneFile(path);
        int calls = 0;
        std::vector<std::vector<glm::vec3>> positions;
        std::vector<std::vector<glm::uvec3>> triangles;
        std::vector<glm::mat4> models;
        SceneLoadOptions options;
        options.onGeometryReady = [&](const Scene& scene) {
            ++calls;
            for (const SceneObject& object : scene.objects) {
                positions.push_back(object.mesh->positions);
                triangles.push_back(object.mesh->triangles);
                models.push_back(object.model);
            }
        };
        const LoadedScene overlapped = loadSceneFile(path, options);
        EXPECT_EQ(calls, 1) << path;
        EXPECT_EQ(overlapped.warnings, whole.warnings) << path;
        ASSERT_EQ(positions.size(), whole.scene.objects.size()) << path;
        for (std::size_t i = 0; i < whole.scene.objects.size(); ++i) {
            const TriangleMesh& mesh = *whole.scene.objects[i].mesh;
            EXPECT_TRUE(sameBytes(positions[i], mesh.positions)) << path << " object " << i;
            EXPECT_TRUE(sameBytes(triangles[i], mesh.triangles)) << path << " object " << i;
            EXPECT_EQ(models[i], whole.scene.objects[i].model) << path << " object " << i;
            EXPECT_TRUE(sameBytes(overlapped.scene.objects[i].mesh->normals, mesh.normals)) << path << " object " << i;
        }
        EXPECT_EQ(overlapped.scene.camera.eye, whole.scene.camera.eye) << path;
    }
}
