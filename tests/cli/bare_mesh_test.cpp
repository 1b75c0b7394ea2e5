// The first thing people try, `celray render model.obj -o out.png`, and the options that adjust
// it: the bare mesh's background, the camera options (--view, --eye, --target, --up, --fovy) on
// any scene, and the warnings from what the camera sees.
#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/cli/scene_arguments.hpp"
#include "tracer/cli/usage_error.hpp"
#include <celray/image_file.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

const std::string kWuson = "/usr/share/assimp/models/OFF/Wuson.off";

std::string sphereFile(const TempDir& dir) {
    const std::string path = dir.file("sphere.ply");
    writePly(path, makeSphere(glm::vec3(0.5f, 1.0f, -2.0f), 1.5f, 64, 32));
    return path;
}

// A 2 x 2 quad in the XZ plane facing +Y, and a scene that looks at it along -Z from (0, 0, 4):
// exactly edge-on unless `tilt` (degrees about X, towards the camera) turns it.
std::string planeScene(const TempDir& dir, float tilt) {
    writeText(dir.file("plane.obj"), "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nf 1 4 3 2\n");
    const std::string path = dir.file("plane.json");
    writeText(path, R"({"image": {"width": 320, "height": 180},
                        "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0]},
                        "objects": [{"mesh": "plane.obj", "rotate": [)" +
                        std::to_string(tilt) + R"(, 1, 0, 0]}]})");
    return path;
}

Scene loadWith(const std::string& scene, const std::function<void(cli::SceneArguments&)>& set) {
    cli::SceneArguments args;
    args.scene = scene;
    set(args);
    cli::StageTimer timer;
    return cli::loadSceneWithArguments(args, timer).scene;
}

// The largest component of the direction from the target to the eye, as a signed axis.
glm::vec3 dominantAxis(const Camera& camera) {
    const glm::vec3 d = glm::normalize(camera.eye - camera.target);
    glm::vec3 axis(0.0f);
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(d[i]) > std::fabs(d[k])) k = i;
    axis[k] = d[k] > 0 ? 1.0f : -1.0f;
    return axis;
}

bool mentions(const Outcome& r, const std::string& text) { return r.output.find(text) != std::string::npos; }

const char* kInwardWarning = ": most of what the camera sees faces away (N·V < 0), so the seed shader draws it black: the mesh is "
                             "probably wound inward; try --flip-normals";

}  // namespace

TEST(BareMeshBackground, OutlineAndEveryBandStandOutAgainstIt) {
    TempDir dir;
    SceneLoadOptions options;
    options.width = 320;
    options.height = 180;
    const Scene scene = loadSceneFile(sphereFile(dir), options).scene;
    EXPECT_EQ(scene.image.background, kBareMeshBackground);
    const Framebuffer fb = renderScene(scene);
    EXPECT_EQ(glm::vec3(fb.at(0, 0)), kBareMeshBackground);
    bool seen[4] = {false, false, false, false};  // outline, low, mid, highlight
    for (std::size_t i = 0; i < fb.records.size(); ++i) {
        const PixelRecord& record = fb.records[i];
        if (record.object == kNoHit) continue;
        const int kind = record.silhouette ? 0 : 1 + int(record.band);
        seen[kind] = true;
        const glm::vec3 difference = glm::abs(glm::vec3(fb.color[i]) - kBareMeshBackground);
        ASSERT_GT(std::max({difference.r, difference.g, difference.b}), 0.2f) << "pixel " << i << " kind " << kind;
    }
    for (int kind = 0; kind < 4; ++kind) EXPECT_TRUE(seen[kind]) << "kind " << kind << " missing: the light rule shows all three bands";
}

TEST(BareMeshBackground, OptionOverridesBareMeshesAndJsonScenes) {
    TempDir dir;
    writeText(dir.file("s.json"), R"({"objects": [{"mesh": "sphere.ply", "scale": 0.1}]})");
    sphereFile(dir);
    for (const std::string& scene : {dir.file("sphere.ply"), dir.file("s.json")}) {
        SCOPED_TRACE(scene);
        const Outcome r = runCelray("render " + scene + " --size 64x36 --background 0.5,0.25,1 -o " + dir.file("out.png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        const Image8 image = readImage8(dir.file("out.png"));
        EXPECT_EQ(image.at(0, 0)[0], 128);
        EXPECT_EQ(image.at(0, 0)[1], 64);
        EXPECT_EQ(image.at(0, 0)[2], 255);
    }
}

TEST(BareMeshBackground, MalformedValueNamesTheOption) {
    TempDir dir;
    const std::string mesh = sphereFile(dir);
    for (const std::string value : {"1,2", "0,0,2", "a,b,c", "0,0,0,0", "-0.1,0,0"}) {
        SCOPED_TRACE(value);
        const Outcome r = runCelray("render " + mesh + " --background=" + value + " -o " + dir.file("out.png"));
        EXPECT_EQ(r.exitCode, cli::kUsageExit) << r.output;
        ASSERT_FALSE(r.lines().empty());
        EXPECT_EQ(r.lines()[0].rfind("celray: --background " + value + ": expected R,G,B", 0), 0u) << r.output;
        EXPECT_FALSE(fileExists(dir.file("out.png")));
    }
}

TEST(BareMeshFramingOptions, ViewPutsTheCameraOnThatSideOfAJsonScene) {
    const std::string scene = sourceDir() + "/scenes/default.json";
    const struct {
        const char* view;
        glm::vec3 axis;
    } cases[] = {{"front", {0, 0, 1}}, {"back", {0, 0, -1}}, {"left", {-1, 0, 0}}, {"right", {1, 0, 0}}, {"top", {0, 1, 0}}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.view);
        const Scene s = loadWith(scene, [&](cli::SceneArguments& a) { a.camera.view = c.view; });
        EXPECT_EQ(dominantAxis(s.camera), c.axis);
    }
    const Scene top = loadWith(scene, [](cli::SceneArguments& a) { a.camera.view = "top"; });
    EXPECT_GT(top.camera.eye.y, std::max(std::fabs(top.camera.eye.x), std::fabs(top.camera.eye.z)));
    // The scene's light stays where the scene put it; a JSON scene's camera is framed, not lit.
    const Scene original = loadWith(scene, [](cli::SceneArguments&) {});
    EXPECT_EQ(top.keyLight().seedPosition(), original.keyLight().seedPosition());
}

TEST(BareMeshFramingOptions, EyeTargetUpAndFovyOverrideTheFramedValues) {
    TempDir dir;
    const std::string mesh = sphereFile(dir);
    const Scene framed = loadWith(mesh, [](cli::SceneArguments&) {});
    const Scene s = loadWith(mesh, [](cli::SceneArguments& a) {
        a.camera.view = "front";
        a.camera.eye = "-1,2,30";
        a.camera.fovy = "30";
    });
    EXPECT_EQ(s.camera.eye, glm::vec3(-1, 2, 30));
    EXPECT_EQ(s.camera.fovy, 30.0f);
    EXPECT_NEAR(glm::distance(s.camera.target, framed.camera.target), 0.0f, 0.05f);  // still the model's centre
    // Near and far were fitted again for the new eye: they enclose the sphere (radius 1.5) from there.
    const float distance = glm::distance(s.camera.eye, glm::vec3(0.5f, 1.0f, -2.0f));
    EXPECT_LT(s.camera.near, distance - 1.5f);
    EXPECT_GT(s.camera.near, 0.5f * (distance - 1.5f));
    EXPECT_GT(s.camera.far, distance + 1.5f);
    // A bare mesh's light follows its camera.
    EXPECT_GT(s.keyLight().seedPosition().z, 30.0f);
    const Scene aimed = loadWith(mesh, [](cli::SceneArguments& a) {
        a.camera.target = "0,0,0";
        a.camera.up = "1,0,0";
    });
    EXPECT_EQ(aimed.camera.target, glm::vec3(0, 0, 0));
    EXPECT_EQ(aimed.camera.up, glm::vec3(1, 0, 0));
}

TEST(BareMeshFramingOptions, UpTellsTheFramingWhichWayAZUpFileStands) {
    TempDir dir;
    // A tall slab along Z: a Z-up model.
    TriangleMesh slab = makeSphere(glm::vec3(0), 1.0f, 32, 16);
    for (glm::vec3& p : slab.positions) p *= glm::vec3(1.0f, 0.4f, 3.0f);
    writePly(dir.file("zup.ply"), slab);
    const Scene s = loadWith(dir.file("zup.ply"), [](cli::SceneArguments& a) { a.camera.up = "0,0,1"; });
    EXPECT_EQ(s.camera.up, glm::vec3(0, 0, 1));
    const glm::vec3 d = glm::normalize(s.camera.eye - s.camera.target);
    EXPECT_NEAR(d.z, std::sin(glm::radians(25.0f)), 1e-3f);  // raised 25 degrees above the model's own up
    EXPECT_LT(d.y, 0.0f);                                     // seen from its front, -Y for a Z-up file
}

TEST(BareMeshFramingOptions, BadValuesNameTheOption) {
    TempDir dir;
    const std::string mesh = sphereFile(dir) + " -o " + dir.file("out.png");
    const struct {
        const char* options;
        const char* firstLine;
    } cases[] = {
        {"--view side", "celray: --view side: expected one of front, back, left, right, top, three-quarter"},
        {"--eye 1,2", "celray: --eye 1,2: expected X,Y,Z: three numbers separated by commas, e.g. 0,1,4"},
        {"--target 1,2,x", "celray: --target 1,2,x: expected X,Y,Z"},
        {"--fovy 180", "celray: --fovy 180: expected degrees in (0, 180), e.g. 45"},
        {"--up 0,0,0", "celray: --up 0,0,0: up is the zero vector"},
        {"--eye 1,1,1 --target 1,1,1", "celray: --eye 1,1,1 --target 1,1,1: camera: eye and target are the same point"},
        {"--view top --up 0,1,0", "celray: --view top --up 0,1,0: camera: up is parallel to the view direction"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.options);
        const Outcome r = runCelray("render " + mesh + " " + c.options);
        EXPECT_EQ(r.exitCode, cli::kUsageExit) << r.output;
        ASSERT_FALSE(r.lines().empty());
        EXPECT_EQ(r.lines()[0].rfind(c.firstLine, 0), 0u) << r.output;
        EXPECT_FALSE(fileExists(dir.file("out.png")));
    }
}

TEST(BareMeshFramingOptions, NegativeCoordinatesAreValuesNotOptions) {
    TempDir dir;
    const Outcome r = runCelray("render " + sphereFile(dir) + " --size 32x18 --eye -1,2,-30 --up 0,1,0 -o " + dir.file("out.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(BareMeshWarnings, InwardWoundOpenMeshIsWarnedAndFlipNormalsSilencesIt) {
    TempDir dir;
    for (const char* command : {"render", "raster"}) {
        SCOPED_TRACE(command);
        const std::string base = std::string(command) + " " + kWuson + " --size 160x90 -o " + dir.file("out.png");
        const Outcome inward = runCelray(base);
        ASSERT_EQ(inward.exitCode, 0) << inward.output;
        const auto lines = inward.lines();
        EXPECT_NE(std::find(lines.begin(), lines.end(), "celray: warning: " + kWuson + kInwardWarning), lines.end()) << inward.output;
        const Outcome flipped = runCelray(base + " --flip-normals");
        ASSERT_EQ(flipped.exitCode, 0) << flipped.output;
        EXPECT_FALSE(mentions(flipped, "faces away")) << flipped.output;
        EXPECT_FALSE(mentions(flipped, "warning")) << flipped.output;
    }
}

TEST(BareMeshWarnings, PlaneSeenExactlyEdgeOnLeavesNothingInView) {
    TempDir dir;
    const std::string scene = planeScene(dir, 0.0f);
    for (const char* command : {"render", "raster"}) {
        SCOPED_TRACE(command);
        const Outcome r = runCelray(std::string(command) + " " + scene + " -o " + dir.file("out.png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_TRUE(mentions(r, "celray: warning: " + scene + ": nothing in view: ")) << r.output;
    }
    // The same plane as a bare mesh: its three-quarter framing sees it well; --view front is edge-on.
    const std::string plane = dir.file("plane.obj") + " --size 160x90 -o " + dir.file("out.png");
    const Outcome framed = runCelray("render " + plane);
    EXPECT_FALSE(mentions(framed, "warning")) << framed.output;
    const Outcome front = runCelray("render " + plane + " --view front");
    EXPECT_TRUE(mentions(front, ": nothing in view: ")) << front.output;
}

TEST(BareMeshWarnings, PlaneSeenNearlyEdgeOnIsAllOutline) {
    TempDir dir;
    const std::string scene = planeScene(dir, 8.0f);  // N.V about sin(8 degrees) = 0.14, under the 0.2 threshold
    for (const char* command : {"render", "raster"}) {
        SCOPED_TRACE(command);
        const Outcome r = runCelray(std::string(command) + " " + scene + " -o " + dir.file("out.png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_TRUE(mentions(r, "celray: warning: " + scene +
                                    ": everything is at the silhouette threshold: an edge-on view (every visible point has "
                                    "max(0, N·V) <= 0.2), so the image is only black outline"))
            << r.output;
        EXPECT_FALSE(mentions(r, "faces away")) << r.output;
    }
}

TEST(BareMeshWarnings, WellFramedMeshAndBundledScenesGetNone) {
    TempDir dir;
    for (const std::string& scene : {sphereFile(dir), sourceDir() + "/scenes/default.json", sourceDir() + "/scenes/many_objects.json"}) {
        SCOPED_TRACE(scene);
        const Outcome r = runCelray("render " + scene + " --size 160x90 -o " + dir.file("out.png"));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_FALSE(mentions(r, "warning")) << r.output;
    }
}

TEST(BareMeshWarnings, AnObjWithAMissingMtlRendersWithAWarning) {
    TempDir dir;
    writeText(dir.file("m.obj"), "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n");
    const Outcome r = runCelray("render " + dir.file("m.obj") + " -o " + dir.file("m.png") + " --size 32x24");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(dir.file("m.obj") + ": mtllib gone.mtl: No such file or directory; default materials used"), std::string::npos)
        << r.output;
    EXPECT_TRUE(fileExists(dir.file("m.png")));
}
