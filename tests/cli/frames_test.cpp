// Sequences: --frame, --frames A-B[:STEP], output patterns (#### and %04d) for -o and --aov, the
// turntable (option and camera.turntable), --skip-existing and the per-frame lines; every frame of a
// sequence byte for byte the frame rendered alone.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <celray/turntable.hpp>
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

const std::string kSize = " --size 64x48 ";

std::string scene() { return sourceDir() + "/scenes/sphere_point.json"; }
std::string bareMesh() { return sourceDir() + "/scenes/meshes/sphere.ply"; }

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

int countOf(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

}  // namespace

TEST(Frames, TurntableCameraTurnsAboutUpAndFrameOneIsTheCamera) {
    Camera camera;
    camera.eye = {0.0f, 1.0f, 4.0f};
    camera.target = {0.0f, 0.0f, 0.0f};
    const Camera first = turntableCamera(camera, 1, 8);
    EXPECT_EQ(first.eye, camera.eye);
    const Camera again = turntableCamera(camera, 9, 8);
    EXPECT_EQ(again.eye, camera.eye);
    // A quarter turn counter-clockwise seen from +Y: +Z goes to +X.
    const Camera quarter = turntableCamera(camera, 3, 8);
    EXPECT_NEAR(quarter.eye.x, 4.0f, 1e-5f);
    EXPECT_NEAR(quarter.eye.y, 1.0f, 1e-5f);
    EXPECT_NEAR(quarter.eye.z, 0.0f, 1e-5f);
    EXPECT_EQ(quarter.target, camera.target);
    EXPECT_EQ(quarter.up, camera.up);
    // A frame's camera depends on its number alone, not on the frames before it.
    const Camera half = turntableCamera(camera, 5, 8);
    EXPECT_NEAR(half.eye.z, -4.0f, 1e-5f);
    EXPECT_EQ(turntableCamera(camera, 5, 8).eye, half.eye);
}

TEST(Frames, EveryFrameOfASequenceIsTheFrameRenderedAlone) {
    TempDir dir;
    for (const char* command : {"render", "raster"}) {
        const std::string c = command;
        const Outcome run = runCelray(c + " " + scene() + kSize + "--lines --turntable 6 --frames 1-5:2 -o " + dir.file(c + ".####.png"));
        ASSERT_EQ(run.exitCode, 0) << run.output;
        EXPECT_NE(run.output.find("celray: frame 3 of 5, "), std::string::npos) << run.output;
        EXPECT_NE(run.output.find(" -> " + dir.file(c + ".0005.png")), std::string::npos) << run.output;
        EXPECT_EQ(countOf(run.output, "celray: frame "), 3) << run.output;
        EXPECT_FALSE(fileExists(dir.file(c + ".0002.png")));
        for (int frame : {1, 3, 5}) {
            const std::string alone = dir.file(c + ".alone" + std::to_string(frame) + ".png");
            const Outcome single = runCelray(c + " " + scene() + kSize + "--lines --turntable 6 --frame " + std::to_string(frame) + " -o " + alone);
            ASSERT_EQ(single.exitCode, 0) << single.output;
            char name[32];
            std::snprintf(name, sizeof name, ".%04d.png", frame);
            EXPECT_TRUE(readBytes(alone) == readBytes(dir.file(c + name))) << c << " frame " << frame;
        }
        // Frame 1 is the scene's own camera: the still, bit for bit.
        ASSERT_EQ(runCelray(c + " " + scene() + kSize + "--lines -o " + dir.file(c + ".still.png")).exitCode, 0);
        EXPECT_TRUE(readBytes(dir.file(c + ".still.png")) == readBytes(dir.file(c + ".0001.png"))) << c;
        // The turn shows: frame 3 is another view.
        EXPECT_FALSE(readBytes(dir.file(c + ".0001.png")) == readBytes(dir.file(c + ".0003.png"))) << c;
    }
}

TEST(Frames, PrintfPatternsAndPassesPerFrame) {
    TempDir dir;
    const Outcome run = runCelray("render " + bareMesh() + kSize + "--turntable 4 -o " + dir.file("f%03d.png") + " --aov " + dir.file("p.#.exr"));
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (int frame = 1; frame <= 4; ++frame) {
        EXPECT_TRUE(fileExists(dir.file("f00" + std::to_string(frame) + ".png"))) << frame;
        EXPECT_TRUE(fileExists(dir.file("p." + std::to_string(frame) + ".exr"))) << frame;
    }
    const Outcome alone = runCelray("render " + bareMesh() + kSize + "--turntable 4 --frame 2 -o " + dir.file("two.png") + " --aov " +
                                    dir.file("two.exr"));
    ASSERT_EQ(alone.exitCode, 0) << alone.output;
    EXPECT_TRUE(readBytes(dir.file("two.png")) == readBytes(dir.file("f002.png")));
    EXPECT_TRUE(readBytes(dir.file("two.exr")) == readBytes(dir.file("p.2.exr")));
}

TEST(Frames, SceneKeyTurnsLikeTheOption) {
    TempDir dir;
    const std::string path = dir.file("t.json");
    writeText(path, "{\"camera\": {\"eye\": [0, 1, 4], \"turntable\": 4}, \"objects\": [{\"mesh\": \"" + bareMesh() + "\"}]}");
    ASSERT_EQ(runCelray("render " + path + kSize + "--frame 2 -o " + dir.file("key.png")).exitCode, 0);
    const std::string plain = dir.file("plain.json");
    writeText(plain, "{\"camera\": {\"eye\": [0, 1, 4]}, \"objects\": [{\"mesh\": \"" + bareMesh() + "\"}]}");
    ASSERT_EQ(runCelray("render " + plain + kSize + "--turntable 4 --frame 2 -o " + dir.file("option.png")).exitCode, 0);
    EXPECT_TRUE(readBytes(dir.file("key.png")) == readBytes(dir.file("option.png")));
    // --turntable 0 turns the scene's turntable off: frame 2 is the still.
    ASSERT_EQ(runCelray("render " + path + kSize + "--turntable 0 --frame 2 -o " + dir.file("off.png")).exitCode, 0);
    ASSERT_EQ(runCelray("render " + plain + kSize + "-o " + dir.file("still.png")).exitCode, 0);
    EXPECT_TRUE(readBytes(dir.file("off.png")) == readBytes(dir.file("still.png")));

    writeText(path, "{\"camera\": {\"turntable\": -2}, \"objects\": [{\"mesh\": \"" + bareMesh() + "\"}]}");
    const Outcome bad = runCelray("render " + path + kSize + "-o " + dir.file("bad.png"));
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.output.find("camera: turntable must be"), std::string::npos) << bad.output;
    writeText(path, "{\"camera\": {\"turntable\": 2.5}, \"objects\": [{\"mesh\": \"" + bareMesh() + "\"}]}");
    EXPECT_EQ(runCelray("render " + path + kSize + "-o " + dir.file("bad.png")).exitCode, 1);
}

TEST(Frames, SkipExistingRendersOnlyTheMissingFrames) {
    TempDir dir;
    const std::string out = dir.file("s.####.png");
    ASSERT_EQ(runCelray("render " + scene() + kSize + "--turntable 4 --frames 1-2 -o " + out).exitCode, 0);
    // A marker in frame 1: skipped frames are not written again.
    writeText(dir.file("s.0001.png"), "kept");
    const Outcome run = runCelray("render " + scene() + kSize + "--turntable 4 --skip-existing -o " + out);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("celray: frame 1 of 4, skipped: " + dir.file("s.0001.png") + " exists"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("celray: frame 2 of 4, skipped"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("celray: frame 4 of 4, "), std::string::npos) << run.output;
    EXPECT_EQ(readBytes(dir.file("s.0001.png")), "kept");
    EXPECT_TRUE(fileExists(dir.file("s.0003.png")));
    EXPECT_TRUE(fileExists(dir.file("s.0004.png")));
}

TEST(Frames, BadFrameOptionsAreOneUsageError) {
    TempDir dir;
    const std::string out = " -o " + dir.file("x.png");
    for (const std::string& bad : {std::string("--frames 5-2"), std::string("--frames 1-4:0"), std::string("--frames a-b"),
                                   std::string("--frame -3"), std::string("--frame 1 --frames 1-2"), std::string("--frames 1-2"),
                                   std::string("--turntable 3"), std::string("--turntable -1")}) {
        const Outcome run = runCelray("render " + scene() + kSize + bad + out);
        EXPECT_EQ(run.exitCode, 2) << bad << ": " << run.output;
        EXPECT_EQ(countOf(run.output, "celray: "), 1) << bad << ": " << run.output;
        EXPECT_FALSE(fileExists(dir.file("x.png"))) << bad;
    }
    const Outcome two = runCelray("render " + scene() + kSize + "--frames 1-2 -o " + dir.file("a#b#.png"));
    EXPECT_EQ(two.exitCode, 2) << two.output;
    EXPECT_NE(two.output.find("2 frame patterns"), std::string::npos) << two.output;
    // A still keeps writing to a name with # in it, as before sequences.
    ASSERT_EQ(runCelray("render " + scene() + kSize + "-o " + dir.file("take#1.png")).exitCode, 0);
    EXPECT_TRUE(fileExists(dir.file("take#1.png")));
}
