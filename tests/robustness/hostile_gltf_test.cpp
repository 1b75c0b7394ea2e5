// Hostile glTF files, each written here, through the command line as a user meets them: offsets
// chosen to wrap the bounds check, an image's buffer view past its buffer, a FIFO as a buffer, a
// sparse-only accessor claiming 2^24 elements, a buffer file far larger than it is declared, URIs
// that lead out of the model's folder, escape sequences in names, a negative light colour, a
// node cycle, a 100 KB data URI. Each ends as one "celray: <file>: ..." line with exit 1 and no
// signal (from `info` and from `render`), or as a correct result.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;
using nlohmann::json;

namespace {

constexpr std::uint64_t kTop = ~std::uint64_t(0);  // 2^64 - 1

std::string quote(const std::string& s) { return "'" + s + "'"; }

// One triangle (POSITION accessor 0, buffer view 0) placed by one node of the default scene.
GltfBuilder triangle() {
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.scene({b.node({{"mesh", b.mesh({{"POSITION", p}})}})});
    return b;
}

// The builder's document with its one buffer in an external file named `uri`, declared as
// `byteLength` bytes (the builder's own buffer size when 0).
void writeWithExternalBuffer(const GltfBuilder& b, const std::string& path, const std::string& uri, std::uint64_t byteLength = 0) {
    json doc = b.doc;
    doc["buffers"] = {{{"byteLength", byteLength ? byteLength : b.buffer.size()}, {"uri", uri}}};
    writeText(path, doc.dump());
}

// Runs `command file` (under `limits`, a shell prefix such as "ulimit -v N;") and expects exit 1
// with exactly one line naming the file and holding `fragment`.
void expectOneLine(const std::string& command, const std::string& file, const std::string& fragment, const std::string& limits = "") {
    const TempDir out;
    const std::string output = command == "render" ? " --size 32x24 -o " + quote(out.file("out.png")) : "";
    const Outcome r = runShell(limits + "exec \"$CELRAY\" " + command + " " + quote(file) + output, 60);
    EXPECT_EQ(r.signal, 0) << command << ": " << r.output;
    EXPECT_EQ(r.exitCode, 1) << command << ": " << r.output;
    const auto lines = r.lines();
    ASSERT_EQ(lines.size(), 1u) << command << ", exactly one line:\n" << r.output;
    EXPECT_EQ(lines[0].rfind("celray: " + file + ": ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(fragment), std::string::npos) << "wanted \"" << fragment << "\" in: " << lines[0];
}

void expectRefused(const std::string& file, const std::string& fragment, const std::string& limits = "") {
    expectOneLine("info", file, fragment, limits);
    expectOneLine("render", file, fragment, limits);
}

// A memory limit for the cases whose failure was unbounded memory. AddressSanitizer reserves
// terabytes of address space, so no ulimit -v can be set under it; there the refusal is checked.
std::string memoryLimit() {
#ifdef CELRAY_SANITIZED
    return "";
#else
    return "ulimit -v 524288; ";  // 512 MiB: a one-triangle render needs far less
#endif
}

}  // namespace

TEST(HostileGltf, OffsetsThatWrapTheBoundsCheckAreRefused) {
    TempDir dir;
    // byteOffset + 36 wraps to 0 (and, smaller, to 4060 bytes before the buffer): both once passed
    // "offset + size <= length" and read memory outside the buffer.
    for (const std::uint64_t offset : {kTop - 35, kTop - 4095}) {
        GltfBuilder b = triangle();
        b.doc["accessors"][0]["byteOffset"] = offset;
        b.writeGltf(dir.file("accessor.gltf"));
        expectRefused(dir.file("accessor.gltf"), "accessor 0 needs 36 bytes of buffer view 0 (from byte " + std::to_string(offset) + ")");
    }
    {  // an index accessor
        GltfBuilder b;
        const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        const int i = b.indices({0, 1, 2});
        b.doc["accessors"][i]["byteOffset"] = kTop - 11;
        b.scene({b.node({{"mesh", b.mesh({{"POSITION", p}}, i)}})});
        b.writeGlb(dir.file("indices.glb"));
        expectRefused(dir.file("indices.glb"), "accessor 1 needs 12 bytes of buffer view 1");
    }
    {  // a buffer view's own offset
        GltfBuilder b = triangle();
        b.doc["bufferViews"][0]["byteOffset"] = kTop - 35;
        b.writeGltf(dir.file("view.gltf"));
        expectRefused(dir.file("view.gltf"), "buffer view 0 reaches past the end of buffer 0");
    }
}

TEST(HostileGltf, AnImagesBufferViewPastItsBufferIsRefused) {
    TempDir dir;
    for (const std::uint64_t offset : {std::uint64_t(0), std::uint64_t(1) << 40}) {
        GltfBuilder b = triangle();
        b.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", 100000000}});
        b.doc["images"] = {{{"bufferView", 1}, {"mimeType", "image/png"}}};
        b.writeGltf(dir.file("image.gltf"));
        expectRefused(dir.file("image.gltf"), "image 0: buffer view 1 reaches past the end of buffer 0");
    }
}

TEST(HostileGltf, AFifoOrAFolderAsABufferIsRefusedWithoutBlocking) {
    TempDir dir;
    const GltfBuilder b = triangle();
    ASSERT_EQ(::mkfifo(dir.file("pipe.bin").c_str(), 0644), 0);
    writeWithExternalBuffer(b, dir.file("fifo.gltf"), "pipe.bin");
    // Opening a FIFO for reading waits for a writer: a check that opens it hangs here (the
    // process is killed at the time limit and the test fails).
    expectRefused(dir.file("fifo.gltf"), "buffer file \"pipe.bin\" is not a regular file");
    std::filesystem::create_directory(dir.file("folder.bin"));
    writeWithExternalBuffer(b, dir.file("folder.gltf"), "folder.bin");
    expectRefused(dir.file("folder.gltf"), "buffer file \"folder.bin\" is not a regular file");
}

TEST(HostileGltf, ASparseOnlyAccessorMayNotClaimMoreThanTheFileHolds) {
    TempDir dir;
    GltfBuilder b;
    const std::uint32_t indices[2] = {1, 2};
    const float values[6] = {1.0f, 0.0f, 0.0f, 0.0f, 3.0f, 0.0f};
    const int indexView = b.bytesView(std::string(reinterpret_cast<const char*>(indices), 8));
    const int valueView = b.bytesView(std::string(reinterpret_cast<const char*>(values), 24));
    const json sparse = {{"count", 2}, {"indices", {{"bufferView", indexView}, {"componentType", 5125}}}, {"values", {{"bufferView", valueView}}}};
    b.doc["accessors"].push_back({{"componentType", 5126}, {"count", 1 << 24}, {"type", "VEC3"}, {"sparse", sparse}});
    b.scene({b.node({{"mesh", b.mesh({{"POSITION", 0}})}})});
    b.writeGltf(dir.file("sparse.gltf"));
    // It once took 1.4 GB for this 1 KB file.
    expectRefused(dir.file("sparse.gltf"), "accessor 0 has no buffer view and claims 16777216 elements, more than the file's buffers hold (32 bytes)",
                  memoryLimit());
    // A small one is read: zeros but for its substitutions (vertex 1 at (1, 0, 0), 2 at (0, 3, 0)).
    b.doc["accessors"][0]["count"] = 3;
    b.writeGltf(dir.file("small.gltf"));
    const Outcome r = runCelray("info " + quote(dir.file("small.gltf")));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("bounds              0 0 0 to 1 3 0"), std::string::npos) << r.output;
}

TEST(HostileGltf, ABufferFileOfAnotherSizeThanDeclaredIsRefusedUnread) {
    TempDir dir;
    const GltfBuilder b = triangle();
    // 5 GB of holes: reading it whole, as tinygltf did before comparing sizes, needs 5 GB.
    { std::ofstream(dir.file("huge.bin"), std::ios::binary); }
    std::filesystem::resize_file(dir.file("huge.bin"), std::uintmax_t(5) << 30);
    writeWithExternalBuffer(b, dir.file("huge.gltf"), "huge.bin", 84);
    expectRefused(dir.file("huge.gltf"), "buffer file \"huge.bin\" has 5368709120 bytes, but the glTF declares its byteLength as 84", memoryLimit());
    // The declared size is read, from a subfolder and through a percent-escape.
    std::filesystem::create_directories(dir.file("sub dir"));
    writeText(dir.file("sub dir/ok.bin"), b.buffer);
    writeWithExternalBuffer(b, dir.file("ok.gltf"), "sub%20dir/ok.bin");
    const Outcome r = runCelray("info " + quote(dir.file("ok.gltf")));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("triangles           1"), std::string::npos) << r.output;
}

TEST(HostileGltf, UrisLeadingOutOfTheModelsFolderAreRefusedAndNothingOfTheFileIsQuoted) {
    TempDir dir;
    std::filesystem::create_directories(dir.file("model/sub"));
    // A secret outside the model's folder, exactly the size the buffer declares (so that reading
    // it would succeed and its bytes would become the triangle).
    const GltfBuilder b = triangle();
    std::string secret = "SECRET-TEXT-";
    while (secret.size() < b.buffer.size()) secret += 'x';
    writeText(dir.file("secret.bin"), secret);
    ASSERT_EQ(::symlink(dir.file("secret.bin").c_str(), dir.file("model/sub/link.bin").c_str()), 0);
    const std::string model = dir.file("model/m.gltf");
    for (const std::string& uri : {std::string("../secret.bin"), std::string("sub/../../secret.bin"), std::string("..%2Fsecret.bin"),
                                   std::string("%2E%2E/secret.bin"), dir.file("secret.bin"), std::string("sub/link.bin")}) {
        SCOPED_TRACE(uri);
        writeWithExternalBuffer(b, model, uri);
        const Outcome r = runShell("exec \"$CELRAY\" info " + quote(model), 60);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        ASSERT_EQ(r.lines().size(), 1u) << r.output;
        EXPECT_EQ(r.lines()[0].rfind("celray: " + model + ": buffer file ", 0), 0u) << r.output;
        EXPECT_NE(r.output.find("celray reads a glTF file's buffers and images from its folder and the folders under it"), std::string::npos)
            << r.output;
        EXPECT_EQ(r.output.find("SECRET"), std::string::npos) << r.output;
    }
    // A symbolic link that stays inside the folder is followed.
    writeText(dir.file("model/inside.bin"), b.buffer);
    ASSERT_EQ(::symlink("../inside.bin", dir.file("model/sub/inner.bin").c_str()), 0);
    writeWithExternalBuffer(b, model, "sub/inner.bin");
    const Outcome inside = runCelray("info " + quote(model));
    EXPECT_EQ(inside.exitCode, 0) << inside.output;
    // An image the same way: the texture code would have read it.
    GltfBuilder textured = triangle();
    textured.doc["images"] = {{{"uri", "..%2Fsecret.png"}}};
    textured.doc["textures"] = {{{"source", 0}}};
    textured.material({1, 1, 1});
    textured.doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    textured.doc["meshes"][0]["primitives"][0]["material"] = 0;
    textured.writeGltf(model);
    expectRefused(model, "image 0's uri \"..%2Fsecret.png\" leads outside the model's folder");
}

TEST(HostileGltf, InfoEscapesTheNamesItPrints) {
    TempDir dir;
    GltfBuilder b = triangle();
    b.doc["meshes"][0]["name"] = "mesh\x1b[2J\a";
    b.material({1, 0, 0});
    b.doc["materials"][0]["name"] = "red\x1b[31m\nline 2";
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["cameras"] = {{{"type", "perspective"}, {"name", "cam\x1b]0;title\a"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}};
    b.doc["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 3}}});
    b.doc["scenes"][0]["nodes"].push_back(1);
    b.writeGltf(dir.file("names.gltf"));
    const Outcome r = runCelray("info " + quote(dir.file("names.gltf")));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char control : {'\x1b', '\a'}) EXPECT_EQ(r.output.find(control), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("  mesh\\x1b[2J\\x07: 1 primitives"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("  red\\x1b[31m\\nline 2: diffuse 1 0 0"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("  cam\\x1b]0;title\\x07: perspective"), std::string::npos) << r.output;
}

TEST(HostileGltf, ANegativeLightColourIsRefused) {
    TempDir dir;
    GltfBuilder b = triangle();
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}, {{"type", "point"}, {"name", "fill"}, {"color", {-1, 0.5, 0.5}}}}}}}};
    for (int light = 0; light < 2; ++light) {
        b.doc["nodes"].push_back({{"translation", {0, light, 3}}, {"extensions", {{"KHR_lights_punctual", {{"light", light}}}}}});
        b.doc["scenes"][0]["nodes"].push_back(int(b.doc["nodes"].size()) - 1);
    }
    b.writeGltf(dir.file("light.gltf"));
    expectRefused(dir.file("light.gltf"), "KHR_lights_punctual light 1 (\"fill\"): color components must not be negative");
}

TEST(HostileGltf, ANodeCycleInAFileWithoutScenesIsNamed) {
    TempDir dir;
    GltfBuilder b;
    const int p = b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    b.node({{"mesh", b.mesh({{"POSITION", p}})}, {"children", {1}}});
    b.node({{"name", "back"}, {"children", {2}}});
    b.node({{"children", {1}}});  // 1 -> 2 -> 1; node 0 is a root whose child is on the cycle
    b.writeGltf(dir.file("cycle.gltf"));
    expectRefused(dir.file("cycle.gltf"), "node 1 (\"back\") is its own ancestor (the node hierarchy has a cycle)");
}

TEST(HostileGltf, AHundredKilobyteDataUriIsCutInTheMessage) {
    TempDir dir;
    GltfBuilder b = triangle();
    json doc = b.doc;
    doc["buffers"] = {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + std::string(100000, 'A') + "!"}}};
    writeText(dir.file("long.gltf"), doc.dump());
    for (const char* command : {"info", "render"}) {
        expectOneLine(command, dir.file("long.gltf"), "not a readable glTF file: Failed to decode 'uri'");
        const std::string output = std::string(command) == "render" ? " -o " + quote(dir.file("o.png")) : "";
        const Outcome r = runCelray(std::string(command) + " " + quote(dir.file("long.gltf")) + output);
        EXPECT_LT(r.output.size(), 600u) << "the URI is quoted whole: " << r.output.size() << " bytes";
        EXPECT_NE(r.output.find("\xE2\x80\xA6"), std::string::npos) << "cut with an ellipsis: " << r.output.substr(0, 400);
    }
}
