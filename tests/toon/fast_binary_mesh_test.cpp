// The fast binary PLY and STL path against OpenMesh's readers on generated files: the same
// positions, normals, triangles, slots, counts and warnings bit for bit, texture coordinates read,
// both byte orders, any thread count, and every broken file left to the readers' checks.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include "toon/mesh/binary/fast_binary_mesh.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

struct PlySpec {
    bool big = false;
    bool doubles = false;
    bool normals = false;
    const char* uv = nullptr;  // "u v", "s t" or "texture_u texture_v"
    bool colour = false;       // a uchar per vertex and per face the fast path must skip
    bool slots = false;        // a face material_index
    const char* countType = "uchar";
    const char* indexType = "int";
    bool extraElement = false;  // an element between vertices and faces
};

class Bytes {
public:
    explicit Bytes(bool big) : big_(big) {}
    template <typename T>
    void put(T value) {
        char b[sizeof(T)];
        std::memcpy(b, &value, sizeof b);
        if (big_)
            for (std::size_t i = 0; i < sizeof b / 2; ++i) std::swap(b[i], b[sizeof b - 1 - i]);
        text.append(b, sizeof b);
    }
    void putType(const std::string& type, long long v) {
        if (type == "uchar") put(std::uint8_t(v));
        else if (type == "uint16" || type == "ushort") put(std::uint16_t(v));
        else if (type == "uint") put(std::uint32_t(v));
        else put(std::int32_t(v));
    }
    std::string text;

private:
    bool big_;
};

// A wavy grid of quads, with a triangle, a pentagon, a face with a repeated corner and a two-corner
// face among them, so fans, drops and counts are all exercised.
struct Polygons {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uv;
    std::vector<std::vector<long long>> faces;
    std::vector<int> slots;
};

Polygons grid(int w, int h, bool allTriangles) {
    Polygons g;
    for (int y = 0; y <= h; ++y)
        for (int x = 0; x <= w; ++x) {
            const float fx = float(x) / float(w), fy = float(y) / float(h);
            g.positions.emplace_back(fx * 3.1f, fy * 2.3f, 0.25f * std::sin(7.0f * fx) * std::cos(5.0f * fy));
            g.normals.push_back(glm::normalize(glm::vec3(0.1f * fx, 0.2f * fy, 1.0f)));
            g.uv.emplace_back(fx, 1.0f - fy);
        }
    auto at = [&](int x, int y) { return (long long)(y * (w + 1) + x); };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const long long a = at(x, y), b = at(x + 1, y), c = at(x + 1, y + 1), d = at(x, y + 1);
            if (allTriangles) {
                g.faces.push_back({a, b, c});
                g.faces.push_back({a, c, d});
            } else if ((x + y) % 7 == 3) {
                g.faces.push_back({a, b, c});
            } else if ((x + y) % 11 == 5) {
                g.faces.push_back({a, b, b, c, d});  // a repeated corner: one fan triangle dropped
            } else if (x == 2 && y == 1) {
                g.faces.push_back({a, b});  // fewer than three corners
            } else {
                g.faces.push_back({a, b, c, d});
            }
            g.slots.push_back((x * 3 + y) % 4);
        }
    if (!allTriangles) g.faces.push_back({at(0, 0), at(1, 0), at(1, 1), at(0, 1), at(0, 0) + 0});  // a pentagon closing on itself
    while (g.slots.size() < g.faces.size()) g.slots.push_back(1);
    return g;
}

std::string plyFile(const PlySpec& s, const Polygons& g) {
    const std::string coord = s.doubles ? "double" : "float";
    std::string header = std::string("ply\nformat ") + (s.big ? "binary_big_endian" : "binary_little_endian") + " 1.0\ncomment celray test\n";
    header += "element vertex " + std::to_string(g.positions.size()) + "\n";
    for (const char* n : {"x", "y", "z"}) header += "property " + coord + " " + n + "\n";
    if (s.colour) header += "property uchar red\n";
    if (s.normals)
        for (const char* n : {"nx", "ny", "nz"}) header += "property float " + std::string(n) + "\n";
    std::string u, v;
    if (s.uv) {
        const std::string names = s.uv;
        u = names.substr(0, names.find(' '));
        v = names.substr(names.find(' ') + 1);
        header += "property float " + u + "\nproperty float " + v + "\n";
    }
    if (s.extraElement) header += "element extra 2\nproperty int value\nproperty float weight\n";
    header += "element face " + std::to_string(g.faces.size()) + "\nproperty list " + s.countType + " " + s.indexType + " vertex_indices\n";
    if (s.colour) header += "property uchar red\n";
    if (s.slots) header += "property int material_index\n";
    header += "end_header\n";
    Bytes b(s.big);
    for (std::size_t i = 0; i < g.positions.size(); ++i) {
        for (int k = 0; k < 3; ++k) s.doubles ? b.put(double(g.positions[i][k]) + 1e-12) : b.put(g.positions[i][k]);
        if (s.colour) b.put(std::uint8_t(i));
        if (s.normals)
            for (int k = 0; k < 3; ++k) b.put(g.normals[i][k]);
        if (s.uv) b.put(g.uv[i].x), b.put(g.uv[i].y);
    }
    if (s.extraElement)
        for (int i = 0; i < 2; ++i) b.put(std::int32_t(i)), b.put(0.5f);
    for (std::size_t f = 0; f < g.faces.size(); ++f) {
        b.putType(s.countType, (long long)g.faces[f].size());
        for (long long index : g.faces[f]) b.putType(s.indexType, index);
        if (s.colour) b.put(std::uint8_t(f));
        if (s.slots) b.put(std::int32_t(g.slots[f]));
    }
    return header + b.text;
}

void write(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
}

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameMesh(const LoadedMesh& fast, const LoadedMesh& readers, const std::string& what, bool sameFile = true) {
    const TriangleMesh& a = *fast.mesh;
    const TriangleMesh& b = *readers.mesh;
    EXPECT_TRUE(sameBits(a.positions, b.positions)) << what;
    EXPECT_TRUE(sameBits(a.normals, b.normals)) << what;
    EXPECT_TRUE(sameBits(a.triangles, b.triangles)) << what << ": " << a.triangles.size() << " vs " << b.triangles.size();
    EXPECT_TRUE(sameBits(a.materialSlots, b.materialSlots)) << what;
    EXPECT_EQ(a.stats.inputVertices, b.stats.inputVertices) << what;
    EXPECT_EQ(a.stats.inputFaces, b.stats.inputFaces) << what;
    EXPECT_EQ(a.stats.droppedDegenerate, b.stats.droppedDegenerate) << what;
    EXPECT_EQ(a.stats.normalsFromFile, b.stats.normalsFromFile) << what;
    EXPECT_EQ(a.stats.closed, b.stats.closed) << what;
    EXPECT_EQ(a.stats.signedVolume, b.stats.signedVolume) << what;
    if (sameFile) EXPECT_EQ(fast.warnings, readers.warnings) << what;
    else EXPECT_EQ(fast.warnings.size(), readers.warnings.size()) << what;
}

bool takenFast(const std::string& bytes, bool stl = false) {
    return stl ? readBinaryStlFast(bytes.data(), bytes.size()).has_value() : readBinaryPlyFast(bytes.data(), bytes.size()).has_value();
}

std::string errorOf(const std::string& path, bool readersOnly) {
    try {
        readersOnly ? loadMeshThroughReaders(path, {}) : loadMesh(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(FastBinaryMesh, PlyVariantsEqualTheReadersBitForBit) {
    TempDir dir;
    const Polygons polygons = grid(23, 17, false), triangles = grid(23, 17, true);
    std::vector<std::pair<std::string, PlySpec>> specs;
    for (bool big : {false, true}) {
        PlySpec s;
        s.big = big;
        specs.push_back({"plain", s});
        PlySpec n = s;
        n.normals = true;
        n.colour = true;
        specs.push_back({"normals, colours", n});
        PlySpec d = s;
        d.doubles = true;
        d.slots = true;
        d.countType = "uint16";
        d.indexType = "uint";
        specs.push_back({"doubles, slots, uint16 counts", d});
        PlySpec e = n;
        e.extraElement = true;
        e.indexType = "ushort";
        e.countType = "int";
        specs.push_back({"extra element, ushort indices", e});
    }
    for (const auto& [name, spec] : specs)
        for (const Polygons* g : {&polygons, &triangles}) {
            const std::string what = name + (spec.big ? " big endian" : " little endian") + (g == &triangles ? ", triangles" : ", polygons");
            const std::string path = dir.file("m.ply");
            const std::string bytes = plyFile(spec, *g);
            write(path, bytes);
            ASSERT_TRUE(takenFast(bytes)) << what;
            const LoadedMesh fast = loadMesh(path), readers = loadMeshThroughReaders(path, {});
            expectSameMesh(fast, readers, what);
            EXPECT_EQ(fast.mesh->materialSlots.empty(), !spec.slots) << what;
            MeshLoadOptions flipped;
            flipped.flipNormals = true;
            flipped.recomputeNormals = true;
            expectSameMesh(loadMesh(path, flipped), loadMeshThroughReaders(path, flipped), what + ", flipped and recomputed");
        }
}

TEST(FastBinaryMesh, PlyTextureCoordinatesUnderEveryName) {
    TempDir dir;
    const Polygons g = grid(5, 4, false);
    for (const char* names : {"u v", "s t", "texture_u texture_v"})
        for (bool big : {false, true}) {
            PlySpec s;
            s.uv = names;
            s.big = big;
            write(dir.file("uv.ply"), plyFile(s, g));
            const LoadedMesh loaded = loadMesh(dir.file("uv.ply"));
            ASSERT_EQ(loaded.mesh->texcoords.size(), g.uv.size()) << names;
            EXPECT_TRUE(sameBits(loaded.mesh->texcoords, g.uv)) << names;
            expectSameMesh(loaded, loadMeshThroughReaders(dir.file("uv.ply"), {}), names);
        }
}

TEST(FastBinaryMesh, EndiannessGivesTheSameMesh) {
    TempDir dir;
    const Polygons g = grid(9, 8, false);
    PlySpec little, big;
    little.normals = big.normals = true;
    big.big = true;
    write(dir.file("le.ply"), plyFile(little, g));
    write(dir.file("be.ply"), plyFile(big, g));
    expectSameMesh(loadMesh(dir.file("le.ply")), loadMesh(dir.file("be.ply")), "little vs big", false);
}

TEST(FastBinaryMesh, ThreadCountDoesNotChangeTheResult) {
    TempDir dir;
    const Polygons g = grid(300, 200, false);  // far more faces than one parallel chunk
    PlySpec s;
    s.slots = true;
    write(dir.file("big.ply"), plyFile(s, g));
    LoadedMesh one;
    {
        const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = loadMesh(dir.file("big.ply"));
    }
    const LoadedMesh all = loadMesh(dir.file("big.ply"));
    expectSameMesh(one, all, "1 thread vs all");
    expectSameMesh(all, loadMeshThroughReaders(dir.file("big.ply"), {}), "fast vs readers");
}

TEST(FastBinaryMesh, BrokenPlyFilesKeepTheReadersMessages) {
    TempDir dir;
    const Polygons g = grid(6, 5, false);
    PlySpec s;
    s.slots = true;
    const std::string good = plyFile(s, g);
    std::vector<std::pair<std::string, std::string>> cases;
    cases.push_back({"truncated in the faces", good.substr(0, good.size() - 7)});
    cases.push_back({"truncated in the vertices", good.substr(0, good.find("end_header\n") + 11 + 20)});
    std::string badIndex = good;
    {
        // The first face's first index (after the header, the vertices and the count byte) past the last vertex.
        const std::size_t at = good.find("end_header\n") + 11 + g.positions.size() * 12 + 1;
        const std::int32_t past = std::int32_t(g.positions.size() + 3);
        std::memcpy(&badIndex[at], &past, 4);
    }
    cases.push_back({"index out of range", badIndex});
    std::string negativeSlot = good;
    {
        const std::int32_t minusOne = -1;
        std::memcpy(&negativeSlot[negativeSlot.size() - 4], &minusOne, 4);
    }
    cases.push_back({"negative material index", negativeSlot});
    std::string nan = good;
    {
        const float value = std::nanf("");
        std::memcpy(&nan[good.find("end_header\n") + 11 + 12 * 3], &value, 4);
    }
    cases.push_back({"NaN coordinate", nan});
    std::string noEnd = good;
    noEnd.replace(noEnd.find("end_header"), 10, "end_hexder");
    cases.push_back({"no end_header", noEnd});
    for (const auto& [what, bytes] : cases) {
        write(dir.file("bad.ply"), bytes);
        const std::string fast = errorOf(dir.file("bad.ply"), false), readers = errorOf(dir.file("bad.ply"), true);
        EXPECT_FALSE(fast.empty()) << what;
        EXPECT_EQ(fast, readers) << what;
        EXPECT_EQ(fast.find('\n'), std::string::npos) << what;
        EXPECT_NE(fast.find("bad.ply"), std::string::npos) << what;
    }
}

namespace {

std::string stlFile(const std::vector<std::array<glm::vec3, 3>>& facets, const char* header = "binary stl from the fast path test") {
    std::string out(80, '\0');
    std::memcpy(&out[0], header, std::strlen(header));
    Bytes b(false);
    b.put(std::uint32_t(facets.size()));
    for (const auto& f : facets) {
        for (int k = 0; k < 3; ++k) b.put(0.0f);
        for (const glm::vec3& p : f)
            for (int k = 0; k < 3; ++k) b.put(p[k]);
        b.put(std::uint16_t(0));
    }
    return out + b.text;
}

std::vector<std::array<glm::vec3, 3>> stlFacets(const Polygons& g) {
    std::vector<std::array<glm::vec3, 3>> facets;
    for (const auto& face : g.faces)
        for (std::size_t k = 2; k < face.size(); ++k)
            facets.push_back({g.positions[std::size_t(face[0])], g.positions[std::size_t(face[k - 1])], g.positions[std::size_t(face[k])]});
    return facets;
}

}  // namespace

TEST(FastBinaryMesh, StlWeldsCornersAsTheReaderDoes) {
    TempDir dir;
    std::vector<std::array<glm::vec3, 3>> facets = stlFacets(grid(40, 30, false));
    // A facet on -0 where its neighbour has 0 (the reader merges them) and one whose corners weld together.
    facets.push_back({glm::vec3(-0.0f, 0.0f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(1.0f, -1.0f, 0.0f)});
    facets.push_back({glm::vec3(2.0f, 2.0f, 2.0f), glm::vec3(2.0f, 2.0f, 2.0f), glm::vec3(3.0f, 2.0f, 2.0f)});
    const std::string bytes = stlFile(facets);
    write(dir.file("m.stl"), bytes);
    ASSERT_TRUE(takenFast(bytes, true));
    const LoadedMesh fast = loadMesh(dir.file("m.stl")), readers = loadMeshThroughReaders(dir.file("m.stl"), {});
    expectSameMesh(fast, readers, "binary stl");
    EXPECT_LT(fast.mesh->vertexCount(), facets.size());  // welded: far fewer vertices than corners
    LoadedMesh one;
    {
        const tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
        one = loadMesh(dir.file("m.stl"));
    }
    expectSameMesh(one, fast, "stl, 1 thread vs all");
}

TEST(FastBinaryMesh, StlOddFilesGoTheReadersWay) {
    TempDir dir;
    const std::vector<std::array<glm::vec3, 3>> facets = stlFacets(grid(3, 3, true));
    std::vector<std::array<glm::vec3, 3>> subnormal = facets, nan = facets;
    subnormal[0][0].x = 1e-40f;
    nan[1][2].y = std::nanf("");
    std::string truncated = stlFile(facets);
    truncated.pop_back();
    const std::pair<const char*, std::string> cases[] = {{"subnormal", stlFile(subnormal)},
                                                         {"nan", stlFile(nan)},
                                                         {"solid header", stlFile(facets, "solid but binary")},
                                                         {"truncated", truncated}};
    for (const auto& [what, bytes] : cases) {
        EXPECT_FALSE(takenFast(bytes, true)) << what;
        write(dir.file("odd.stl"), bytes);
        EXPECT_EQ(errorOf(dir.file("odd.stl"), false), errorOf(dir.file("odd.stl"), true)) << what;
    }
}
