// Using celray as a back end from C++: explicit matrices from a raster program give the same image
// as the scene file's lookAt/perspective description.
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/celray.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

TEST(PublicApi, ExplicitMatricesRenderTheSameImageAsLookAt) {
    Scene described = sceneWithMesh(makeTorus(glm::vec3(0), 1.0f, 0.4f, 48, 24), 160, 120);
    described.camera.eye = glm::vec3(1, 2, 4);
    described.camera.target = glm::vec3(0, 0, 0);
    described.camera.fovy = 50.0f;
    Scene explicitScene = described;
    explicitScene.camera = Camera::fromMatrices(described.camera.view(), described.camera.projection(160, 120));
    validateScene(explicitScene);
    const Framebuffer a = renderScene(described, true);
    const Framebuffer b = renderScene(explicitScene, true);
    ASSERT_EQ(a.color.size(), b.color.size());
    int covered = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        EXPECT_EQ(a.color[i], b.color[i]) << "pixel " << i;
        covered += a.records[i].object != kNoHit;
    }
    EXPECT_GT(covered, 1000);
    EXPECT_NEAR(glm::distance(explicitScene.camera.eye, described.camera.eye), 0.0f, 1e-5f);
}

TEST(PublicApi, SingularExplicitMatricesAreRefused) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0), 1.0f, 8, 4), 10, 10);
    scene.camera = Camera::fromMatrices(glm::mat4(0.0f), glm::mat4(1.0f));
    EXPECT_THROW(validateScene(scene), std::exception);
}

// ---- The public API as a host program uses it (<celray/celray.hpp> only, below this line). ----

namespace {

Scene smallDefaultScene(int width = 96, int height = 54) {
    SceneLoadOptions options;
    options.width = width;
    options.height = height;
    return loadScene(sourceDir() + "/scenes/default.json", options);
}

std::size_t differingPixels(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) n += a.color[i] != b.color[i];
    return n;
}

}  // namespace

TEST(PublicApi, LoadSceneErrorsAreOneLineNamingTheFile) {
    TempDir dir;
    const std::string path = dir.file("scene.json");
    writeText(path, "{\"camera\": {\"fovy\": \"wide\"}}");
    try {
        loadScene(path);
        FAIL() << "a mistyped key was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
        EXPECT_NE(message.find("camera.fovy"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    EXPECT_THROW(loadScene(dir.file("missing.json")), Error);
}

// Shadows are the scene's setting: render(scene) casts them when the scene asks, with no option.
TEST(PublicApi, RenderTakesShadowsFromTheScene) {
    Scene scene = loadScene(sourceDir() + "/scenes/many_objects.json");
    scene.image.width = 160;
    scene.image.height = 90;
    ASSERT_TRUE(scene.shadows) << "many_objects.json asks for shadows";
    const Image withShadows = render(scene);
    scene.shadows = false;
    const Image without = render(scene);
    EXPECT_GT(differingPixels(withShadows, without), 100u) << "the scene's shadows were not cast";
    scene.shadows = true;
    const Image again = render(scene, TraceScene(scene));
    EXPECT_EQ(differingPixels(withShadows, again), 0u);
}

TEST(PublicApi, AMeshFromArraysRendersAsTheSameMeshReadFromAFile) {
    TempDir dir;
    const TriangleMesh sphere = makeSphere(glm::vec3(0.0f), 1.0f, 48, 24);
    writePly(dir.file("sphere.ply"), sphere, false);
    MeshArrays arrays;
    arrays.positions = sphere.positions;
    arrays.triangles = sphere.triangles;  // no normals: computed as for a file without them
    const LoadedMesh fromArrays = meshFromArrays(arrays, "host sphere");
    MeshLoadOptions recompute;
    recompute.recomputeNormals = true;
    const LoadedMesh fromFile = loadMesh(dir.file("sphere.ply"), recompute);
    ASSERT_EQ(fromArrays.mesh->normals.size(), fromFile.mesh->normals.size());
    EXPECT_TRUE(fromArrays.mesh->normals == fromFile.mesh->normals);
    EXPECT_TRUE(fromArrays.mesh->positions == fromFile.mesh->positions) << "ASCII PLY must round-trip every float";

    Scene scene;
    scene.source = "host scene";
    scene.image.width = 80;
    scene.image.height = 60;
    scene.camera.eye = glm::vec3(0.0f, 0.5f, 3.5f);
    SceneObject object;
    object.mesh = fromArrays.mesh;
    scene.objects.push_back(object);
    const Image a = render(scene);
    scene.objects[0].mesh = fromFile.mesh;
    EXPECT_EQ(differingPixels(a, render(scene)), 0u);
}

TEST(PublicApi, MeshFromArraysRefusesWhatAFileWouldBeRefusedFor) {
    MeshArrays good;
    good.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    good.triangles = {{0, 1, 2}};
    EXPECT_EQ(meshFromArrays(good, "tri").mesh->triangleCount(), 1u);
    const auto messageOf = [](const MeshArrays& arrays) {
        try {
            meshFromArrays(arrays, "host mesh");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    MeshArrays nan = good;
    nan.positions[1].y = std::nanf("");
    EXPECT_EQ(messageOf(nan), "host mesh: vertex 1 has a non-finite coordinate (NaN or inf)");
    MeshArrays outOfRange = good;
    outOfRange.triangles.push_back({0, 2, 3});
    EXPECT_EQ(messageOf(outOfRange), "host mesh: triangle 1 references a vertex past the last (3 vertices)");
    MeshArrays normals = good;
    normals.normals = {{0, 0, 1}};
    EXPECT_EQ(messageOf(normals), "host mesh: has 1 normals for 3 vertices (give one per vertex, or none)");
    MeshArrays flat = good;
    flat.positions[2] = {2, 0, 0};
    EXPECT_EQ(messageOf(flat), "host mesh: has no triangle with non-zero area (1 degenerate dropped)");
}

TEST(PublicApi, RenderRasterAndCompareAgreeOnABundledScene) {
    const Scene scene = smallDefaultScene();
    const Image traced = render(scene);
    const Image raster = renderRaster(scene);
    ASSERT_EQ(raster.width, traced.width);
    ASSERT_EQ(raster.height, traced.height);
    const Image8 traced8 = toImage8(traced), raster8 = toImage8(raster);
    std::size_t same = 0;
    for (std::size_t i = 0; i < traced8.pixels.size(); i += 3)
        same += std::equal(&traced8.pixels[i], &traced8.pixels[i] + 3, &raster8.pixels[i]);
    EXPECT_GT(same, traced8.pixels.size() / 3 * 99 / 100) << "raster and trace should agree almost everywhere";

    const CompareResult result = compare(scene);
    EXPECT_TRUE(result.passed()) << result.unexplained << " unexplained pixels";
    EXPECT_EQ(result.unexplained, result.analysis.metrics.unexplained());
    EXPECT_TRUE(result.trace.pixels == traced8.pixels) << "compare traces what render() traces";
    EXPECT_TRUE(result.raster.pixels == raster8.pixels) << "compare rasterises what renderRaster() draws";
}

TEST(PublicApi, WriteImageWritesWhatToImage8Holds) {
    TempDir dir;
    const Image image = render(smallDefaultScene(40, 30));
    writeImage(image, dir.file("out.png"));
    const Image8 read = readImage8(dir.file("out.png"));
    EXPECT_TRUE(read.pixels == toImage8(image).pixels);
    try {
        writeImage(image, dir.file("no/such/out.png"));
        FAIL() << "a missing folder was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(dir.file("no/such/out.png") + ": ", 0), 0u) << e.what();
    }
}

// A build asked to stop fails with an Error (Embree's RTC_ERROR_CANCELLED through the progress
// monitor) and releases what it had made: under LeakSanitizer (tests/run_extra_checks.sh) a leaked
// device, scene or geometry fails this test.
TEST(PublicApi, ACancelledBuildThrowsAndReleasesEverything) {
    const Scene scene = loadScene(sourceDir() + "/scenes/many_objects.json");
    const std::atomic<bool> stop{true};
    BuildOptions options;
    options.cancel = &stop;
    try {
        const TraceScene traced(scene, options);
        FAIL() << "the build did not stop";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("RTC_ERROR_CANCELLED"), std::string::npos) << e.what();
    }
    const std::atomic<bool> go{false};
    options.cancel = &go;
    EXPECT_GT(TraceScene(scene, options).triangleCount(), 0u);
}
