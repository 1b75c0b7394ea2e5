// Hostile images through the command line: a header that claims far more pixels than the file
// holds, a texture cut short or corrupt, a ramp that is a FIFO or a device. Each must end as exactly
// one line "celray: <file>: ...", exit 1, in both back ends alike (render and raster), with nothing
// of a library's own chatter ("libpng error", "OIIO DEBUG") beside it.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray::testing;

namespace {

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (const unsigned char byte : bytes) {
        crc ^= byte;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string be32(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

// A PNG of 8-bit RGB whose header claims width x height and whose IDAT holds `idat`.
std::string png(std::uint32_t width, std::uint32_t height, const std::string& idat) {
    const std::string header = be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
    return std::string("\x89PNG\r\n\x1a\n", 8) + pngChunk("IHDR", header) + pngChunk("IDAT", idat) + pngChunk("IEND", "");
}

// A whole 4 x 4 PNG: zlib in stored (uncompressed) blocks, so the test needs no compressor.
std::string smallPng() {
    std::string raw;
    for (int y = 0; y < 4; ++y) {
        raw += '\0';  // no filter
        for (int x = 0; x < 4; ++x) raw += std::string{char(60 * x), char(60 * y), char(200)};
    }
    std::uint32_t a = 1, b = 0;  // Adler-32
    for (const unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    const std::uint16_t n = std::uint16_t(raw.size());
    const std::string stored = std::string("\x78\x01\x01", 3) + char(n & 0xFF) + char(n >> 8) + char(~n & 0xFF) + char((~n >> 8) & 0xFF);
    return png(4, 4, stored + raw + be32((b << 16) | a));
}

// 69 bytes in all: a header claiming 60000 x 60000 and 12 bytes of pixel data.
std::string claimingPng(std::uint32_t side) { return png(side, side, std::string("\x78\x9c\x63\x60\x18\x05\xa3\x60\x14\x0c\x77\x00", 12)); }

// Radiance HDR and TIFF headers claiming 60000 x 60000, with almost nothing after them.
std::string claimingHdr() { return "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 60000 +X 60000\n" + std::string(24, '\x01'); }
std::string claimingTiff() {
    auto le16 = [](std::uint16_t v) { return std::string{char(v & 0xFF), char(v >> 8)}; };
    auto le32 = [](std::uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
    const std::uint32_t tags[][4] = {{256, 4, 1, 60000}, {257, 4, 1, 60000}, {258, 3, 1, 8},     {259, 3, 1, 1},  {262, 3, 1, 1},
                                     {273, 4, 1, 8},     {277, 3, 1, 1},     {278, 4, 1, 60000}, {279, 4, 1, 60000}};
    std::string s = "II*" + std::string(1, '\0') + le32(8) + le16(9);
    for (const auto& t : tags) s += le16(std::uint16_t(t[0])) + le16(std::uint16_t(t[1])) + le32(t[2]) + le32(t[3]);
    return s + le32(0);
}

void writeBytes(const std::string& path, const std::string& bytes) { writeText(path, bytes); }

const char* kQuadObj = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n";

std::string scene(const std::string& mesh, const std::string& material, const std::string& toon = "") {
    return R"({"image": {"width": 32, "height": 24}, "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "up": [0, 1, 0],)"
           R"( "fovy": 45, "near": 0.1, "far": 20}, "light": {"position": [3, 4, 5, 1]},)" +
           (toon.empty() ? std::string() : R"( "toon": )" + toon + ",") + R"( "objects": [{"mesh": ")" + mesh + "\"" +
           (material.empty() ? std::string() : R"(, "material": )" + material) + "}]}";
}

// Runs `command` (render or raster) on `sceneFile` and expects one line naming `file` and holding
// `fragment`, exit 1, and no output image.
void expectOneLine(const TempDir& dir, const std::string& command, const std::string& sceneFile, const std::string& file,
                   const std::string& fragment) {
    const std::string output = dir.file(command + ".png");
    std::remove(output.c_str());  // an earlier case's
    const Outcome r = runShell("exec \"$CELRAY\" " + command + " '" + sceneFile + "' -o '" + output + "'", 60);
    SCOPED_TRACE(command + " " + sceneFile);
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const auto lines = r.lines();
    ASSERT_EQ(lines.size(), 1u) << "exactly one line:\n" << r.output;
    EXPECT_EQ(lines[0].rfind("celray: " + file + ": ", 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(fragment), std::string::npos) << "wanted \"" << fragment << "\" in: " << lines[0];
    EXPECT_FALSE(fileExists(output));
}

void expectBothRefuse(const TempDir& dir, const std::string& sceneFile, const std::string& file, const std::string& fragment) {
    expectOneLine(dir, "render", sceneFile, file, fragment);
    expectOneLine(dir, "raster", sceneFile, file, fragment);
}

}  // namespace

TEST(HostileImages, AHugeClaimedTextureSizeIsRefusedBeforeDecoding) {
    TempDir dir;
    writeText(dir.file("quad.obj"), kQuadObj);
    struct Case {
        const char* name;
        std::string bytes;
    };
    const Case cases[] = {{"claim.png", claimingPng(60000)}, {"claim.hdr", claimingHdr()}, {"claim.tif", claimingTiff()}};
    for (const Case& c : cases) {
        ASSERT_TRUE(c.bytes.size() < 200) << c.name;
        writeBytes(dir.file(c.name), c.bytes);
        writeText(dir.file(std::string(c.name) + ".json"), scene("quad.obj", std::string(R"({"texture": ")") + c.name + "\"}"));
        expectBothRefuse(dir, dir.file(std::string(c.name) + ".json"), dir.file(c.name), "claims 60000 x 60000 pixels");
    }
    EXPECT_EQ(claimingPng(60000).size(), 69u);
    // Under the size limit but more than 69 bytes can hold: refused on the file's size.
    writeBytes(dir.file("claim16k.png"), claimingPng(16000));
    writeText(dir.file("claim16k.json"), scene("quad.obj", R"({"texture": "claim16k.png"})"));
    expectBothRefuse(dir, dir.file("claim16k.json"), dir.file("claim16k.png"), "more than its 69 bytes can hold");
}

TEST(HostileImages, AHugeClaimInAnMtlMapKdOrAnEmbeddedGltfImageIsRefused) {
    TempDir dir;
    writeBytes(dir.file("claim.png"), claimingPng(60000));
    writeText(dir.file("m.mtl"), "newmtl t\nKd 1 1 1\nmap_Kd claim.png\n");
    writeText(dir.file("quad.obj"), std::string("mtllib m.mtl\nusemtl t\n") + kQuadObj);
    writeText(dir.file("obj.json"), scene("quad.obj", ""));
    expectBothRefuse(dir, dir.file("obj.json"), dir.file("claim.png"), "claims 60000 x 60000 pixels");

    GltfBuilder b;
    const int p = b.positions({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}});
    const int uv = b.vec2s({{0, 0}, {1, 0}, {1, 1}});
    // With normals: a primitive without them loses its texture coordinates today (flat normals).
    const int normal = b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
    b.doc["images"] = {{{"bufferView", b.bytesView(claimingPng(60000))}, {"mimeType", "image/png"}}};
    b.doc["textures"] = {{{"source", 0}}};
    const int m = b.material({1, 1, 1});
    b.doc["materials"][m]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
    b.node({{"mesh", b.mesh({{"POSITION", p}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}, -1, m)}});
    b.scene({0});
    b.writeGlb(dir.file("model.glb"));
    writeText(dir.file("glb.json"), scene("model.glb", ""));
    // An embedded image is named by its mesh file (TextureRef::path: "model.glb#image0").
    for (const char* command : {"render", "raster"}) {
        const Outcome r = runShell("exec \"$CELRAY\" " + std::string(command) + " '" + dir.file("glb.json") + "' -o '" + dir.file("o.png") + "'", 60);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        ASSERT_EQ(r.lines().size(), 1u) << r.output;
        EXPECT_EQ(r.lines()[0].rfind("celray: " + dir.file("model.glb#image0: "), 0), 0u) << r.lines()[0];
        EXPECT_NE(r.lines()[0].find("claims 60000 x 60000 pixels"), std::string::npos) << r.lines()[0];
    }
}

TEST(HostileImages, ATruncatedOrCorruptTextureIsRefusedByBothBackEnds) {
    TempDir dir;
    writeText(dir.file("quad.obj"), kQuadObj);
    const std::string whole = smallPng();
    writeBytes(dir.file("whole.png"), whole);
    writeText(dir.file("whole.json"), scene("quad.obj", R"({"texture": "whole.png"})"));
    for (const char* command : {"render", "raster"}) {
        const Outcome r = runShell("exec \"$CELRAY\" " + std::string(command) + " '" + dir.file("whole.json") + "' -o '" + dir.file("w.png") + "'", 60);
        EXPECT_EQ(r.exitCode, 0) << command << ": the whole file renders\n" << r.output;
    }
    // Cut inside the pixel data (the stored block's bytes), and one byte of it changed (its
    // chunk checksum then fails).
    writeBytes(dir.file("cut.png"), whole.substr(0, whole.size() / 2));
    std::string corrupt = whole;
    corrupt[60] = char(corrupt[60] ^ 0x55);
    writeBytes(dir.file("corrupt.png"), corrupt);
    for (const char* name : {"cut.png", "corrupt.png"}) {
        writeText(dir.file(std::string(name) + ".json"), scene("quad.obj", std::string(R"({"texture": ")") + name + "\"}"));
        expectBothRefuse(dir, dir.file(std::string(name) + ".json"), dir.file(name), "truncated or corrupt");
    }
}

TEST(HostileImages, ARampThatIsAFifoADeviceOrAHugeClaimIsRefused) {
    TempDir dir;
    writeText(dir.file("quad.obj"), kQuadObj);
    writeText(dir.file("ramp.json"), scene("quad.obj", "", R"({"ramp": "ramp.png"})"));
    ASSERT_EQ(::mkfifo(dir.file("ramp.png").c_str(), 0600), 0);
    expectBothRefuse(dir, dir.file("ramp.json"), dir.file("ramp.png"), "not a regular file");
    ::unlink(dir.file("ramp.png").c_str());
    ASSERT_EQ(::symlink("/dev/zero", dir.file("ramp.png").c_str()), 0);
    expectBothRefuse(dir, dir.file("ramp.json"), dir.file("ramp.png"), "not a regular file");
    ::unlink(dir.file("ramp.png").c_str());
    writeBytes(dir.file("ramp.png"), claimingPng(20000));
    expectBothRefuse(dir, dir.file("ramp.json"), dir.file("ramp.png"), "claims 20000 x 20000 pixels");
    writeBytes(dir.file("ramp.png"), claimingPng(16000));
    expectBothRefuse(dir, dir.file("ramp.json"), dir.file("ramp.png"), "more than its 69 bytes can hold");
    // PNG bytes under another name are read as PNG (libspng), not left to libpng's own message.
    const std::string whole = smallPng();
    writeBytes(dir.file("ramp.tif"), whole.substr(0, whole.size() / 2));
    writeText(dir.file("tif.json"), scene("quad.obj", "", R"({"ramp": "ramp.tif"})"));
    expectBothRefuse(dir, dir.file("tif.json"), dir.file("ramp.tif"), "truncated or corrupt");
}

TEST(HostileImages, ATruncatedExrOrHdrTextureIsRefusedByBothBackEnds) {
    // These go through OpenImageIO alone; its texture cache reads the pixels on the first lookup and
    // only returned the fill colour on a failure there (the tracer rendered black with exit 0). A
    // cut uncompressed TIFF is not among them: OpenImageIO reads its missing rows as zeros in both
    // back ends alike, with no error to pass on.
    TempDir dir;
    writeText(dir.file("quad.obj"), kQuadObj);
    celray::Image8 noise;
    noise.width = noise.height = 64;
    noise.channels = 3;
    std::uint32_t state = 12345;
    for (int i = 0; i < 64 * 64 * 3; ++i) noise.pixels.push_back(std::uint8_t((state = state * 1664525u + 1013904223u) >> 24));
    for (const char* name : {"t.exr", "t.hdr"}) {
        celray::writeImage(noise, dir.file(name));
        std::ifstream in(dir.file(name), std::ios::binary);
        const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GT(whole.size(), 1000u) << name;
        const std::string cut = std::string("cut_") + name;
        writeBytes(dir.file(cut), whole.substr(0, whole.size() * 2 / 3));
        writeText(dir.file(cut + ".json"), scene("quad.obj", R"({"texture": ")" + cut + "\"}"));
        expectBothRefuse(dir, dir.file(cut + ".json"), dir.file(cut), "cannot read the texture: ");
    }
}
