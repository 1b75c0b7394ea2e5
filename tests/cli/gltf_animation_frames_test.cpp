// glTF animation through the frame loop: a sliding cube, a moving camera and a moving light, each
// visible in the frames; every frame of a sequence byte for byte the frame rendered alone (render
// and raster, which pose the same frame); the BVH built once and refit; --animation, --fps and
// `celray info`.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

const std::string kSize = " --size 96x64 ";

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

// A cube of side 1 around the origin, one normal per face, wound outward.
int cubeMesh(GltfBuilder& b) {
    std::vector<glm::vec3> p, n;
    std::vector<std::uint32_t> idx;
    for (int axis = 0; axis < 3; ++axis)
        for (const float side : {-1.0f, 1.0f}) {
            glm::vec3 normal(0.0f);
            normal[axis] = side;
            const glm::vec3 u(normal.y, normal.z, normal.x), v = glm::cross(normal, u);
            const auto base = std::uint32_t(p.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                p.push_back(0.5f * (normal + c.x * u + c.y * v));
                n.push_back(normal);
            }
            for (const std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + k);
        }
    return b.mesh({{"POSITION", b.positions(p)}, {"NORMAL", b.vec3s(n)}}, b.indices(idx));
}

// What moves over 1 s (LINEAR): "object" slides the cube from x -1.5 to 1.5, "camera" moves the
// camera from x -1 to 1, "light" moves the key light from the left to the right.
void writeScene(const std::string& path, const std::string& moving) {
    GltfBuilder b;
    const int cube = b.node({{"mesh", cubeMesh(b)}, {"translation", {0, 3, 0}}, {"rotation", {0.2, 0.3, 0, 0.93}}});
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "cam"}, {"perspective", {{"yfov", 0.6}, {"znear", 0.5}, {"zfar", 50}}}}};
    const int camera = b.node({{"camera", 0}, {"translation", {0, 0, 8}}});
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
    const int light = b.node({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {-6, 2, 4}}});
    b.scene({cube, camera, light});
    const int input = b.scalars({0.0f, 1.0f});
    int node = cube, output = b.vec3s({{-1.5f, 0, 0}, {1.5f, 0, 0}});
    if (moving == "camera") node = camera, output = b.vec3s({{-1, 0, 8}, {1, 0, 8}});
    if (moving == "light") node = light, output = b.vec3s({{-6, 2, 4}, {6, 2, 4}});
    if (moving == "camera" || moving == "light") b.doc["nodes"][cube]["translation"] = {0, 0, 0};
    b.doc["animations"] = {{{"name", "slide"},
                            {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
                            {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", "translation"}}}}}}}};
    b.writeGltf(path);
}

// The mean x of the pixels that are not the background (the corner's colour), and their count.
struct Coverage {
    double x = 0.0;
    int pixels = 0;
};
Coverage coverage(const std::string& path) {
    const Image8 image = readImage8(path);
    Coverage c;
    const std::uint8_t* background = image.at(0, 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.at(x, y);
            if (std::abs(p[0] - background[0]) + std::abs(p[1] - background[1]) + std::abs(p[2] - background[2]) <= 6) continue;
            c.x += x;
            ++c.pixels;
        }
    if (c.pixels > 0) c.x /= c.pixels;
    return c;
}

std::string frameFile(const TempDir& dir, const std::string& stem, int frame) {
    char name[32];
    std::snprintf(name, sizeof name, ".%04d.png", frame);
    return dir.file(stem + name);
}

}  // namespace

TEST(GltfAnimationFrames, TheObjectMovesAndEachFrameIsTheFrameRenderedAlone) {
    TempDir dir;
    const std::string scene = dir.file("slide.gltf");
    writeScene(scene, "object");
    for (const char* command : {"render", "raster"}) {
        const std::string c = command;
        const Outcome run = runCelray(c + " " + scene + kSize + "--fps 4 --frames 1-6 -v -o " + dir.file(c + ".####.png"));
        ASSERT_EQ(run.exitCode, 0) << run.output;
        // Frames 1..5 are 0, 0.25 ... 1 s: the cube slides right; frame 6 is past the end and holds.
        double previous = -1.0;
        for (int frame = 1; frame <= 5; ++frame) {
            const Coverage cover = coverage(frameFile(dir, c, frame));
            EXPECT_GT(cover.pixels, 100) << c << " frame " << frame;
            EXPECT_GT(cover.x, previous + 5.0) << c << " frame " << frame;
            previous = cover.x;
        }
        EXPECT_TRUE(readBytes(frameFile(dir, c, 5)) == readBytes(frameFile(dir, c, 6))) << c;
        for (const int frame : {1, 3, 6}) {
            const std::string alone = dir.file(c + ".alone.png");
            const Outcome single = runCelray(c + " " + scene + kSize + "--fps 4 --frame " + std::to_string(frame) + " -o " + alone);
            ASSERT_EQ(single.exitCode, 0) << single.output;
            EXPECT_TRUE(readBytes(alone) == readBytes(frameFile(dir, c, frame))) << c << " frame " << frame;
        }
        if (c == "render") {
            // One BVH: each frame's node transforms refit it (frame 1 too: the rest pose is elsewhere);
            // frame 6 holds frame 5's pose, so nothing is done.
            EXPECT_NE(run.output.find("celray: animation \"slide\" (1 s) at 4 fps: bvh built once, 5 refits, 1 kept, 0 rebuilds"), std::string::npos)
                << run.output;
        }
    }
    // The raster back end poses the same frame: the cube's pixels lie where the ray tracer's do.
    for (int frame = 1; frame <= 5; ++frame) {
        const Coverage traced = coverage(frameFile(dir, "render", frame)), drawn = coverage(frameFile(dir, "raster", frame));
        EXPECT_NEAR(traced.x, drawn.x, 1.0) << "frame " << frame;
        EXPECT_NEAR(traced.pixels, drawn.pixels, traced.pixels * 0.05) << "frame " << frame;
    }
    // The still of an animated file is frame 1 (time 0), not the rest pose.
    ASSERT_EQ(runCelray("render " + scene + kSize + "-o " + dir.file("still.png")).exitCode, 0);
    EXPECT_TRUE(readBytes(dir.file("still.png")) == readBytes(frameFile(dir, "render", 1)));
}

TEST(GltfAnimationFrames, TheCameraAndTheLightAnimate) {
    TempDir dir;
    writeScene(dir.file("camera.gltf"), "camera");
    writeScene(dir.file("light.gltf"), "light");
    ASSERT_EQ(runCelray("render " + dir.file("camera.gltf") + kSize + "--frames 1-25:24 -o " + dir.file("cam.####.png")).exitCode, 0);
    // The camera moves right by 2: the cube moves left in the picture.
    const Coverage first = coverage(frameFile(dir, "cam", 1)), last = coverage(frameFile(dir, "cam", 25));
    EXPECT_GT(first.x - last.x, 10.0);
    const Outcome lit = runCelray("render " + dir.file("light.gltf") + kSize + "--frames 1-25:24 -o " + dir.file("light.####.png"));
    ASSERT_EQ(lit.exitCode, 0) << lit.output;
    // The light moves across: the same pixels are covered, shaded otherwise.
    const Coverage left = coverage(frameFile(dir, "light", 1)), right = coverage(frameFile(dir, "light", 25));
    EXPECT_EQ(left.pixels, right.pixels);
    EXPECT_FALSE(readBytes(frameFile(dir, "light", 1)) == readBytes(frameFile(dir, "light", 25)));
}

TEST(GltfAnimationFrames, AnimationOptionsAndInfo) {
    TempDir dir;
    const std::string scene = dir.file("slide.gltf");
    writeScene(scene, "object");
    const Outcome wrong = runCelray("render " + scene + kSize + "--animation walk -o " + dir.file("x.png"));
    EXPECT_EQ(wrong.exitCode, 1);
    EXPECT_EQ(wrong.output, "celray: " + scene + ": has no animation named \"walk\" (its animations: \"slide\")\n");
    EXPECT_EQ(runCelray("render " + scene + kSize + "--animation slide -o " + dir.file("x.png")).exitCode, 0);
    const Outcome fps = runCelray("render " + scene + kSize + "--fps nan -o " + dir.file("x.png"));
    EXPECT_NE(fps.exitCode, 0);
    EXPECT_NE(fps.output.find("--fps"), std::string::npos) << fps.output;
    const Outcome obj = runCelray("render " + sourceDir() + "/scenes/meshes/sphere.ply" + kSize + "--animation slide -o " + dir.file("x.png"));
    EXPECT_EQ(obj.exitCode, 1);
    EXPECT_NE(obj.output.find("in glTF files and scenes with glTF meshes only"), std::string::npos) << obj.output;
    const Outcome info = runCelray("info " + scene);
    ASSERT_EQ(info.exitCode, 0) << info.output;
    EXPECT_NE(info.output.find("animations          1\n  slide: 1 s, 1 channels (translation), LINEAR (played by default)\n"), std::string::npos)
        << info.output;
}

TEST(GltfAnimationFrames, AScenesFpsTimesItsFramesAndTheOptionOverridesIt) {
    TempDir dir;
    writeScene(dir.file("slide.gltf"), "object");
    const std::string camera = R"("camera": {"eye": [0, 0, 8], "target": [0, 0, 0], "fovy": 35}, "light": {"position": [-6, 2, 4, 1]})";
    writeText(dir.file("four.json"), "{\"fps\": 4, " + camera + ", \"objects\": [{\"mesh\": \"slide.gltf\", \"animation\": \"slide\"}]}");
    writeText(dir.file("plain.json"), "{" + camera + ", \"objects\": [{\"mesh\": \"slide.gltf\"}]}");
    const auto frame3 = [&](const std::string& scene, const std::string& extra, const std::string& out) {
        const Outcome run = runCelray("render " + dir.file(scene) + kSize + "--frame 3 " + extra + " -o " + dir.file(out));
        EXPECT_EQ(run.exitCode, 0) << run.output;
        return readBytes(dir.file(out));
    };
    const std::string fromScene = frame3("four.json", "", "a.png");
    EXPECT_TRUE(fromScene == frame3("plain.json", "--fps 4", "b.png"));  // 0.5 s both
    EXPECT_FALSE(fromScene == frame3("plain.json", "", "c.png"));        // 24 fps: 1/12 s
    EXPECT_TRUE(fromScene == frame3("four.json", "--fps 4", "d.png"));
    EXPECT_FALSE(fromScene == frame3("four.json", "--fps 8", "e.png"));  // the option beats the scene
}
