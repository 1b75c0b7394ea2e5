// Texture coordinates of ASCII PLY files. OpenMesh's PLY reader hands them to no importer unless
// asked and knows only two of the three names in use, so the structure walk collects them; these
// tests hold that path to what the fast binary path reads from the same mesh.
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A 3 x 2 grid of quads whose texture coordinates are exact in binary (multiples of 1/8) and
// differ per vertex, so a swapped u and v or a shifted vertex shows.
struct Grid {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uv;
    std::vector<std::vector<int>> quads;
};

Grid grid() {
    Grid g;
    for (int y = 0; y <= 2; ++y)
        for (int x = 0; x <= 3; ++x) {
            g.positions.emplace_back(float(x), float(y), 0.0f);
            g.uv.emplace_back(0.125f * float(x), 0.25f + 0.375f * float(y));
        }
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            const int a = y * 4 + x;
            g.quads.push_back({a, a + 1, a + 5, a + 4});
        }
    return g;
}

// `names` is "u v", "s t" or "texture_u texture_v"; `extra` adds a vertex colour before the
// coordinates and a vertex list property after them (the walk's rewrite path).
std::string asciiPly(const Grid& g, const std::string& names, bool extra) {
    const std::string u = names.substr(0, names.find(' ')), v = names.substr(names.find(' ') + 1);
    std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(g.positions.size()) + "\n";
    s += "property float x\nproperty float y\nproperty float z\n";
    if (extra) s += "property uchar red\n";
    s += "property float " + u + "\nproperty float " + v + "\n";
    if (extra) s += "property list uchar int neighbours\n";
    s += "element face " + std::to_string(g.quads.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < g.positions.size(); ++i) {
        const glm::vec3 p = g.positions[i];
        s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + " ";
        if (extra) s += "200 ";
        s += std::to_string(g.uv[i].x) + " " + std::to_string(g.uv[i].y);
        if (extra) s += " 2 7 9";
        s += "\n";
    }
    for (const auto& q : g.quads) s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
    return s;
}

template <typename T>
void put(std::string& out, T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof b);
    out.append(b, sizeof b);
}

std::string binaryPly(const Grid& g) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(g.positions.size()) + "\n";
    s += "property float x\nproperty float y\nproperty float z\nproperty float u\nproperty float v\n";
    s += "element face " + std::to_string(g.quads.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < g.positions.size(); ++i) {
        put(s, g.positions[i].x), put(s, g.positions[i].y), put(s, g.positions[i].z);
        put(s, g.uv[i].x), put(s, g.uv[i].y);
    }
    for (const auto& q : g.quads) {
        put(s, std::uint8_t(4));
        for (int k : q) put(s, std::int32_t(k));
    }
    return s;
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

}  // namespace

TEST(PlyTexcoords, AsciiUnderEveryNameEqualsTheBinaryFile) {
    TempDir dir;
    const Grid g = grid();
    writeBytes(dir.file("binary.ply"), binaryPly(g));
    const LoadedMesh binary = loadMesh(dir.file("binary.ply"));
    ASSERT_EQ(binary.mesh->texcoords.size(), g.uv.size());
    for (const char* names : {"u v", "s t", "texture_u texture_v"})
        for (bool extra : {false, true}) {
            const std::string what = std::string(names) + (extra ? ", with a colour and a vertex list" : "");
            writeBytes(dir.file("ascii.ply"), asciiPly(g, names, extra));
            const LoadedMesh ascii = loadMesh(dir.file("ascii.ply"));
            ASSERT_EQ(ascii.mesh->texcoords.size(), g.uv.size()) << what;
            for (std::size_t i = 0; i < g.uv.size(); ++i) {
                EXPECT_EQ(ascii.mesh->texcoords[i], g.uv[i]) << what << ", vertex " << i;
                EXPECT_EQ(ascii.mesh->texcoords[i], binary.mesh->texcoords[i]) << what << ", vertex " << i;
            }
            EXPECT_EQ(ascii.mesh->triangles, binary.mesh->triangles) << what;
        }
}

TEST(PlyTexcoords, OnlyOneOfThePairIsNoTexcoords) {
    TempDir dir;
    std::string text = asciiPly(grid(), "u v", false);
    text.replace(text.find("property float v\n"), 17, "property float w\n");
    writeBytes(dir.file("half.ply"), text);
    EXPECT_TRUE(loadMesh(dir.file("half.ply")).mesh->texcoords.empty());
}

TEST(PlyTexcoords, ABadCoordinateNamesTheVertex) {
    TempDir dir;
    std::string text = asciiPly(grid(), "texture_u texture_v", false);
    const std::size_t body = text.find("end_header\n") + 11;
    const std::size_t line2 = text.find('\n', body) + 1;  // vertex 1
    const std::size_t last = text.rfind(' ', text.find('\n', line2));
    text.replace(last + 1, text.find('\n', line2) - last - 1, "abc");
    writeBytes(dir.file("bad.ply"), text);
    const std::string message = errorOf([&] { loadMesh(dir.file("bad.ply")); });
    EXPECT_NE(message.find("bad.ply"), std::string::npos) << message;
    EXPECT_NE(message.find("vertex 1 (of 12): texture_v"), std::string::npos) << message;
}
