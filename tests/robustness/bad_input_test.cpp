// Bad input through the command line, one case each: celray must answer with exit 1, exactly one
// line "celray: <file>: <what is wrong>", and no output file; and the repairs it makes (zero-area
// triangles, non-unit normals, inward winding, non-manifold edges) must be warned about.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

const char* kCubeObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Renders `input` (plus options) to out.png in `dir` and expects the refusal described above.
void expectRefusal(const TempDir& dir, const std::string& input, const std::string& options, const std::string& fragment,
                   const std::string& fileInMessage = "") {
    const std::string output = dir.file("out.png");
    const Outcome r = runShell("exec \"$CELRAY\" render " + quote(input) + " " + options + " -o " + quote(output), 30);
    const std::string named = fileInMessage.empty() ? input : fileInMessage;
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const auto lines = r.lines();
    ASSERT_EQ(lines.size(), 1u) << "exactly one line:\n" << r.output;
    EXPECT_EQ(lines[0].rfind("celray: " + named + ": ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(fragment), std::string::npos) << "wanted \"" << fragment << "\" in: " << lines[0];
    EXPECT_FALSE(fileExists(output)) << "a refused render must not write " << output;
}

// A scene around cube.obj with one section replaced, as JSON text.
std::string sceneWith(const std::string& camera, const std::string& light = R"({"position": [3, 4, 5, 1]})",
                      const std::string& image = R"({"width": 32, "height": 24})") {
    return R"({"image": )" + image + R"(, "camera": )" + camera + R"(, "light": )" + light +
           R"(, "objects": [{"mesh": "cube.obj"}]})";
}

const char* kGoodCamera = R"({"eye": [2, 2, 3], "target": [0.5, 0.5, 0.5], "up": [0, 1, 0], "fovy": 45, "near": 0.1, "far": 20})";

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::string le32(std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); }
std::string f32(float v) { return std::string(reinterpret_cast<const char*>(&v), 4); }

// A binary PLY triangle with per-vertex normals; `nan` replaces one value.
std::string binaryPly(bool nanCoordinate, bool nanNormal) {
    std::string s =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const float p[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (int v = 0; v < 3; ++v) {
        for (int k = 0; k < 3; ++k) s += f32(nanCoordinate && v == 1 && k == 1 ? std::nanf("") : p[v][k]);
        for (int k = 0; k < 3; ++k) s += f32(nanNormal && v == 2 && k == 0 ? std::nanf("") : (k == 2 ? 1.0f : 0.0f));
    }
    s += '\x03' + le32(0) + le32(1) + le32(2);
    return s;
}

bool hasLine(const Outcome& r, const std::string& fragment) {
    for (const std::string& line : r.lines())
        if (line.find(fragment) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(BadInput, MissingFolderFifoAndDeviceInputsAreRefusedWithoutBlocking) {
    TempDir dir;
    expectRefusal(dir, dir.file("missing.obj"), "", "cannot open mesh file (No such file or directory)");
    expectRefusal(dir, dir.file("missing.json"), "", "cannot open scene file (No such file or directory)");
    std::filesystem::create_directory(dir.file("folder.obj"));
    expectRefusal(dir, dir.file("folder.obj"), "", "is a folder, not a mesh file");
    // Opening a FIFO for reading blocks until a writer appears; celray must not open it at all.
    ASSERT_EQ(::mkfifo(dir.file("pipe.ply").c_str(), 0644), 0);
    expectRefusal(dir, dir.file("pipe.ply"), "", "is not a regular file");
    ASSERT_EQ(::mkfifo(dir.file("pipe.json").c_str(), 0644), 0);
    expectRefusal(dir, dir.file("pipe.json"), "", "is not a regular file");
}

TEST(BadInput, UnreadableFileIsRefused) {
    TempDir dir;
    // The unprivileged user must be able to reach the folder and write the output there.
    std::filesystem::permissions(dir.path(), std::filesystem::perms::all);
    writeText(dir.file("secret.obj"), kCubeObj);
    std::filesystem::permissions(dir.file("secret.obj"), std::filesystem::perms::none);
    const std::string output = dir.file("out.png");
    const Outcome r = runShell(celray::testing::unprivileged() + "\"$CELRAY\" render " + dir.file("secret.obj") + " -o " + output);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.lines()[0], "celray: " + dir.file("secret.obj") + ": cannot open mesh file (Permission denied)");
    EXPECT_FALSE(fileExists(output));
}

TEST(BadInput, UnknownFormatsAreRefused) {
    TempDir dir;
    writeText(dir.file("points.xyz"), "0 0 0\n1 0 0\n0 1 0\n");
    expectRefusal(dir, dir.file("points.xyz"), "", "unknown file type \".xyz\"");
    writeText(dir.file("noextension"), kCubeObj);
    expectRefusal(dir, dir.file("noextension"), "", "unknown file type");
    // A scene naming a mesh of an unknown format names the mesh.
    writeText(dir.file("m.3ds"), "junk");
    writeText(dir.file("s.json"), R"({"objects": [{"mesh": "m.3ds"}]})");
    expectRefusal(dir, dir.file("s.json"), "", "unknown mesh format \".3ds\"", dir.file("m.3ds"));
}

TEST(BadInput, EmptyMeshesAreRefused) {
    TempDir dir;
    for (const char* name : {"empty.obj", "empty.ply", "empty.off", "empty.stl"}) {
        writeText(dir.file(name), "");
        expectRefusal(dir, dir.file(name), "", "the file is empty (0 bytes)");
    }
    writeText(dir.file("comments.obj"), "# nothing but a comment\n\n");
    expectRefusal(dir, dir.file("comments.obj"), "", "the mesh is empty (no vertices)");
    writeText(dir.file("zero.off"), "OFF\n0 0 0\n");
    expectRefusal(dir, dir.file("zero.off"), "", "empty");
}

TEST(BadInput, PointsOrLinesOnlyAreRefused) {
    TempDir dir;
    writeText(dir.file("lines.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
    expectRefusal(dir, dir.file("lines.obj"), "", "has 3 vertices but no faces (points or lines only)");
    writeText(dir.file("cloud.ply"),
              "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 1 1\n");
    expectRefusal(dir, dir.file("cloud.ply"), "", "has 2 vertices but no faces (points or lines only)");
    writeText(dir.file("cloud.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
    expectRefusal(dir, dir.file("cloud.off"), "", "but no faces (points or lines only)");
}

TEST(BadInput, NonFiniteCoordinatesAreRefusedInEveryFormat) {
    TempDir dir;
    writeText(dir.file("nan.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expectRefusal(dir, dir.file("nan.obj"), "", "line 2: vertex has a non-finite value (NaN or inf)");
    writeText(dir.file("inf.off"), "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n");
    expectRefusal(dir, dir.file("inf.off"), "", "vertex 1 has a non-finite coordinate or normal (NaN or inf)");
    writeText(dir.file("nan.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                   "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 -nan\n0 1 0\n3 0 1 2\n");
    expectRefusal(dir, dir.file("nan.ply"), "", "vertex 1 (of 3) has a non-finite z (NaN or inf)");
    writeBytes(dir.file("binary-nan.ply"), binaryPly(true, false));
    expectRefusal(dir, dir.file("binary-nan.ply"), "", "vertex 1 has a non-finite coordinate (NaN or inf)");
}

TEST(BadInput, NonFiniteNormalsAreRefusedInTextAndRecomputedFromBinary) {
    TempDir dir;
    writeText(dir.file("nan-normal.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn inf 0 1\nf 1//1 2//2 3//1\n");
    expectRefusal(dir, dir.file("nan-normal.obj"), "", "line 5: normal has a non-finite value (NaN or inf)");
    writeText(dir.file("nan-normal.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                          "property float nx\nproperty float ny\nproperty float nz\nelement face 1\n"
                                          "property list uchar int vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 nan 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    expectRefusal(dir, dir.file("nan-normal.ply"), "", "has a non-finite nx (NaN or inf)");
    // A binary value can be read, so the file's normals are replaced by computed ones, with a warning.
    writeBytes(dir.file("binary-nan-normal.ply"), binaryPly(false, true));
    const Outcome r = runShell("exec \"$CELRAY\" render " + dir.file("binary-nan-normal.ply") + " --size 16x16 -o " + dir.file("n.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: warning: " + dir.file("binary-nan-normal.ply") + ": 1 vertex normals in the file are zero or non-finite; "
                           "all normals recomputed from the faces"))
        << r.output;
    EXPECT_TRUE(fileExists(dir.file("n.png")));
}

TEST(BadInput, IndicesOutOfRangeAreRefused) {
    TempDir dir;
    writeText(dir.file("range.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    expectRefusal(dir, dir.file("range.off"), "", "face 0 (counting from 0) references vertex 7, but the file has 3 vertices (0 to 2)");
    // OBJ counts from 1: its numbers and its line, as the file has them.
    writeText(dir.file("range.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
    expectRefusal(dir, dir.file("range.obj"), "", "line 5: face 2 references vertex 9, but the file has 3 vertices");
    writeText(dir.file("range.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
    expectRefusal(dir, dir.file("range.ply"), "", "face 0 (counting from 0) references vertex 3, but the file has 3 vertices (0 to 2)");
    writeText(dir.file("corners.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
    expectRefusal(dir, dir.file("corners.off"), "", "the file ends inside face 0 (of 1), which declares 4000000000 corners");
}

TEST(BadInput, ZeroAreaTrianglesAreDroppedCountedAndWarned) {
    TempDir dir;
    writeText(dir.file("d.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 1 2 4\nf 2 4 5\n");
    const Outcome r = runShell("exec \"$CELRAY\" render " + dir.file("d.obj") + " --size 16x16 --verbose -o " + dir.file("d.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: warning: " + dir.file("d.obj") + ": dropped 2 zero-area triangles")) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: 1 triangles,")) << r.output;
    EXPECT_TRUE(fileExists(dir.file("d.png")));
    // Only zero-area triangles: nothing left to render is a refusal.
    writeText(dir.file("flat.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
    expectRefusal(dir, dir.file("flat.obj"), "", "has no triangle with non-zero area (1 degenerate dropped)");
}

TEST(BadInput, NonUnitNormalsAreRenormalisedAndZeroNormalsRecomputedWithWarnings) {
    TempDir dir;
    writeText(dir.file("long.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n");
    Outcome r = runShell("exec \"$CELRAY\" render " + dir.file("long.obj") + " --size 16x16 -o " + dir.file("a.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: warning: " + dir.file("long.obj") + ": 3 vertex normals in the file were not unit length; renormalised"))
        << r.output;
    writeText(dir.file("zero.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 0\nf 1//1 2//2 3//1\n");
    r = runShell("exec \"$CELRAY\" render " + dir.file("zero.obj") + " --size 16x16 -o " + dir.file("b.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: warning: " + dir.file("zero.obj") + ": 1 vertex normals in the file are zero or non-finite; "
                           "all normals recomputed from the faces"))
        << r.output;
}

TEST(BadInput, CameraErrors) {
    TempDir dir;
    writeText(dir.file("cube.obj"), kCubeObj);
    const std::string scene = dir.file("s.json");
    auto refuse = [&](const std::string& camera, const std::string& fragment) {
        writeText(scene, sceneWith(camera));
        expectRefusal(dir, scene, "", "camera: " + fragment);
    };
    refuse(R"({"eye": [1, 2, 3], "target": [1, 2, 3]})", "eye and target are the same point");
    refuse(R"({"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 1, 0]})", "up is parallel to the view direction");
    refuse(R"({"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, -3, 0]})", "up is parallel to the view direction");
    refuse(R"({"up": [0, 0, 0]})", "up is the zero vector");
    for (const char* fovy : {"0", "180", "-10", "200"}) refuse(std::string(R"({"fovy": )") + fovy + "}", "fovy must be in (0, 180) degrees");
    refuse(R"({"near": 0})", "near must be > 0");
    refuse(R"({"near": -1})", "near must be > 0");
    refuse(R"({"near": 2, "far": 2})", "far must be > near");
    refuse(R"({"near": 2, "far": 1})", "far must be > near");
    refuse(R"({"near": 1e19, "far": 1e20, "eye": [0, 0, 5]})", "eye, target, fovy, near and far give view or projection matrices that overflow float");
    refuse(R"({"eye": [0, 0, 1e18], "near": 0.1, "far": 2e18})", "the eye is at coordinate 1e+18");
    // And the good camera renders, so the refusals above are about the camera alone.
    writeText(scene, sceneWith(kGoodCamera));
    const Outcome r = runShell("exec \"$CELRAY\" render " + scene + " -o " + dir.file("ok.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(BadInput, ImageSizeErrorsAreRefusedBeforeAllocating) {
    TempDir dir;
    writeText(dir.file("cube.obj"), kCubeObj);
    const std::string scene = dir.file("s.json");
    writeText(scene, sceneWith(kGoodCamera, R"({"position": [3, 4, 5, 1]})", R"({"width": 0, "height": 24})"));
    expectRefusal(dir, scene, "", "image: width and height must be positive, got 0x24");
    writeText(scene, sceneWith(kGoodCamera, R"({"position": [3, 4, 5, 1]})", R"({"width": 32, "height": -5})"));
    expectRefusal(dir, scene, "", "image: width and height must be positive, got 32x-5");
    writeText(scene, sceneWith(kGoodCamera, R"({"position": [3, 4, 5, 1]})", R"({"width": 4000000000, "height": 5})"));
    expectRefusal(dir, scene, "", "image.width: integer out of range");
    writeText(scene, sceneWith(kGoodCamera, R"({"position": [3, 4, 5, 1]})", R"({"width": 40000, "height": 100})"));
    expectRefusal(dir, scene, "", "image: 40000x100 is larger than the limit of 32768 pixels a side");
    // The same sizes from --size are usage errors that name the option (tests/cli/usage_errors_test.cpp).
    writeText(scene, sceneWith(kGoodCamera));
    for (const char* size : {"0x10", "-4x10", "40000x100"}) {
        const Outcome r = runShell("exec \"$CELRAY\" render " + scene + " --size " + size + " -o " + dir.file("out.png"));
        EXPECT_EQ(r.exitCode, 2) << r.output;
        ASSERT_EQ(r.lines().size(), 2u) << r.output;
        EXPECT_EQ(r.lines()[0].rfind(std::string("celray: --size ") + size + ": ", 0), 0u) << r.output;
        EXPECT_FALSE(fileExists(dir.file("out.png")));
    }
    // A framebuffer that cannot fit must be refused, with the size, before anything that large is
    // allocated (an allocation would fail as "out of memory" instead).
    const std::string output = dir.file("big.png");
#ifndef CELRAY_SANITIZED
    // Under a 4 GiB address-space limit, 20000x20000 (about 12 GiB) cannot fit.
    const Outcome r = runShell("ulimit -v 4194304; exec \"$CELRAY\" render " + scene + " --size 20000x20000 -o " + output);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.lines()[0], "celray: " + scene + ": image: 20000x20000 needs 12 GiB of framebuffer, more than half of the "
                                                   "address-space limit (ulimit -v), 4.00 GiB");
#else
    // AddressSanitizer reserves terabytes of address space, so no ulimit -v can be set; the
    // machine's memory is the limit instead, which the largest allowed image exceeds on any
    // machine with less than 70 GB.
    const double bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
    if (bytes > 66e9) GTEST_SKIP() << "this machine's memory holds a 32768x32768 framebuffer";
    const Outcome r = runShell("exec \"$CELRAY\" render " + scene + " --size 32768x32768 -o " + output);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_NE(r.lines()[0].find("image: 32768x32768 needs 33 GiB of framebuffer, more than half of"), std::string::npos) << r.output;
#endif
    EXPECT_FALSE(fileExists(output));
}

TEST(BadInput, LightAtTheCameraIsRefused) {
    TempDir dir;
    writeText(dir.file("cube.obj"), kCubeObj);
    writeText(dir.file("s.json"), sceneWith(kGoodCamera, R"({"position": [2, 2, 3, 1]})"));
    expectRefusal(dir, dir.file("s.json"), "", "lights[0].position: is at the camera eye");
}

TEST(BadInput, MalformedJsonGivesLineAndColumn) {
    TempDir dir;
    writeText(dir.file("s.json"), "{\n  \"image\": {\"width\": 32,, \"height\": 24},\n  \"objects\": []\n}\n");
    expectRefusal(dir, dir.file("s.json"), "", "malformed JSON: parse error at line 2, column 25");
    writeText(dir.file("t.json"), "{\"objects\": [{\"mesh\": \"a.obj\"}]");
    expectRefusal(dir, dir.file("t.json"), "", "malformed JSON: parse error at line 1, column 32");
    writeText(dir.file("u.json"), "{\"image\": {\"width\": 1e999}}");
    expectRefusal(dir, dir.file("u.json"), "", "malformed JSON: number overflow");
}

TEST(BadInput, WrongTypeForAKeyNamesTheKey) {
    TempDir dir;
    writeText(dir.file("cube.obj"), kCubeObj);
    auto refuse = [&](const std::string& json, const std::string& fragment) {
        writeText(dir.file("s.json"), json);
        expectRefusal(dir, dir.file("s.json"), "", fragment);
    };
    refuse(R"({"camera": {"fovy": "wide"}, "objects": [{"mesh": "cube.obj"}]})", "camera.fovy: expected a number, got a string");
    refuse(R"({"image": {"width": 12.5}, "objects": [{"mesh": "cube.obj"}]})", "image.width: expected an integer, got a number");
    refuse(R"({"shadows": 1, "objects": [{"mesh": "cube.obj"}]})", "shadows: expected true or false, got an integer");
    refuse(R"({"objects": {"mesh": "cube.obj"}})", "objects: expected a non-empty array of objects");
    refuse(R"({"objects": [{"mesh": 7}]})", "objects[0].mesh: expected a string, got an integer");
    refuse(R"({"camera": {"eye": [0, 1]}, "objects": [{"mesh": "cube.obj"}]})", "camera.eye: expected an array of 3 numbers, got an array of 2");
    refuse(R"({"camera": {"eye": [0, 1, 1e300]}, "objects": [{"mesh": "cube.obj"}]})", "camera.eye: elements must be finite and within float range");
}

TEST(BadInput, InwardWoundClosedMeshIsWarnedAndFlipNormalsFixesIt) {
    TempDir dir;
    // The cube with every face's winding reversed: closed, negative signed volume.
    writeText(dir.file("inward.obj"),
              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
              "f 2 3 4 1\nf 8 7 6 5\nf 5 6 2 1\nf 6 7 3 2\nf 7 8 4 3\nf 8 5 1 4\n");
    // On black, as the seed clears, so the brightest pixel below is the cube's (a bare mesh's own
    // background is light).
    const Outcome bad = runShell("exec \"$CELRAY\" render " + dir.file("inward.obj") + " --background 0,0,0 --size 48x48 -o " +
                                 dir.file("bad.png"));
    EXPECT_EQ(bad.exitCode, 0) << bad.output;
    EXPECT_TRUE(hasLine(bad, "celray: warning: " + dir.file("inward.obj") +
                                 ": closed mesh whose normals point inward; the seed shader renders it black (use --flip-normals)"))
        << bad.output;
    // And what the camera sees says the same.
    EXPECT_TRUE(hasLine(bad, "celray: warning: " + dir.file("inward.obj") +
                                 ": most of what the camera sees faces away (N·V < 0), so the seed shader draws it black: the "
                                 "mesh is probably wound inward; try --flip-normals"))
        << bad.output;
    const Outcome good = runShell("exec \"$CELRAY\" render " + dir.file("inward.obj") +
                                  " --background 0,0,0 --flip-normals --size 48x48 -o " + dir.file("good.png"));
    EXPECT_EQ(good.exitCode, 0) << good.output;
    EXPECT_FALSE(hasLine(good, "--flip-normals")) << good.output;
    // Where the cube covers the image, flipping lights it: the brightest pixel gets brighter.
    auto brightest = [](const Image8& image) {
        int best = 0;
        for (std::size_t i = 0; i + 2 < image.pixels.size(); i += std::size_t(image.channels))
            best = std::max(best, image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2]);
        return best;
    };
    const Image8 before = readImage8(dir.file("bad.png")), after = readImage8(dir.file("good.png"));
    EXPECT_GT(brightest(after), brightest(before) + 60);
}

TEST(BadInput, NonManifoldEdgesAreCountedWarnedAndKept) {
    TempDir dir;
    // Three triangles on the edge 1-2: a fin OpenMesh's mesh kernel would split off.
    writeText(dir.file("fin.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
    const Outcome r = runShell("exec \"$CELRAY\" render " + dir.file("fin.obj") + " --size 16x16 --verbose -o " + dir.file("fin.png"));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "celray: warning: " + dir.file("fin.obj") + ": 1 non-manifold edges (shared by more than two triangles); kept as they are"))
        << r.output;
    EXPECT_TRUE(hasLine(r, "celray: 3 triangles,")) << "none dropped:\n" << r.output;
}
