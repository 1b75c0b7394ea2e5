// celray's OBJ reader: per-corner normals and texture coordinates (vertices split only where their
// corners differ), negative indices, polygons, "\" continuations and CRLF, the same arrays for any
// thread count and chunk size, MTL materials through tinyobjloader, and the one-line errors with
// the file's line numbers.
#include <cstring>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "tests/support/test_support.hpp"
#include "toon/mesh/obj/obj_parse.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// The cube: 8 shared positions, one normal per face, each face's corners "v//n".
const char* kFlatCube =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
    "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
    "f 2//4 3//4 7//4 6//4\nf 3//5 4//5 8//5 7//5\nf 4//6 1//6 5//6 8//6\n";

ObjContents parse(const std::string& text, std::size_t chunkBytes = kObjChunkBytes) {
    return parseObj(text.data(), text.size(), "t.obj", chunkBytes);
}

std::string parseError(const std::string& text) {
    return errorOf([&] { parse(text); });
}

// An OBJ of every kind of statement: a grid of quads with vt and vn, usemtl groups, comments,
// negative indices, an unused vertex, CRLF on some lines.
std::string mixedObj(int n) {
    std::ostringstream s;
    s << "# generated\nmtllib none.mtl\no grid\n";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) s << "v " << x * 0.5 << ' ' << y * 0.25 << ' ' << (x * y % 7) * 0.125 << (x % 3 ? "\n" : "\r\n");
    s << "v 9 9 9\n";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) s << "vt " << x / double(n) << ' ' << y / double(n) << '\n';
    s << "vn 0 0 1\nvn 0 1 0\n";
    for (int y = 0; y < n; ++y) {
        if (y % 3 == 0) s << "usemtl m" << (y / 3) % 4 << "\ng row\ns 1\n";
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            s << "f " << a << '/' << a << '/' << 1 + (x % 2) << ' ' << b << '/' << b << '/' << 1 + (x % 2) << ' ' << c << '/' << c << '/'
              << 1 + (x % 2) << ' ' << d << '/' << d << '/' << 1 + (x % 2) << '\n';
        }
    }
    s << "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n";
    return s.str();
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

TEST(ObjReader, FlatCubeKeepsOneNormalPerFaceCorner) {
    const ObjContents c = parse(kFlatCube);
    const MeshArrays& a = c.arrays;
    ASSERT_EQ(a.positions.size(), 24u);  // each of 8 positions on three faces with three normals
    ASSERT_EQ(a.normals.size(), 24u);
    ASSERT_EQ(a.triangles.size(), 12u);
    EXPECT_TRUE(a.texcoords.empty());
    // The first corner of each position keeps the file's own number.
    for (int i = 0; i < 8; ++i) EXPECT_EQ(a.positions[i], glm::vec3(i == 1 || i == 2 || i == 5 || i == 6, i == 2 || i == 3 || i == 6 || i == 7, i >= 4));
    // Every triangle's three normals are its face's normal, which its winding agrees with.
    for (const glm::uvec3& t : a.triangles) {
        const glm::vec3 n = a.normals[t.x];
        EXPECT_EQ(a.normals[t.y], n);
        EXPECT_EQ(a.normals[t.z], n);
        const glm::vec3 geometric = glm::cross(a.positions[t.y] - a.positions[t.x], a.positions[t.z] - a.positions[t.x]);
        EXPECT_GT(glm::dot(geometric, n), 0.0f);
    }
    TempDir dir;
    writeText(dir.file("cube.obj"), kFlatCube);
    const LoadedMesh loaded = loadMesh(dir.file("cube.obj"));
    EXPECT_TRUE(loaded.mesh->stats.normalsFromFile);
    EXPECT_TRUE(loaded.mesh->stats.closed == false);  // split vertices: the stored mesh has borders
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
}

TEST(ObjReader, SmoothCornersKeepOneVertexPerPosition) {
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nf 1//1 2//2 3//3\nf 2//2 4//4 3//3\n");
    EXPECT_EQ(c.arrays.positions.size(), 4u);
    EXPECT_EQ(c.arrays.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {1, 3, 2}}));
}

TEST(ObjReader, TextureCoordinatesAreReadPerCorner) {
    // Two triangles sharing an edge whose vt differ on one side: a UV seam splits vertex 2.
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0.25 0.5\nvt 1 0\nvt 0 1\nvt 0.75 0.125 0\nvt 0.5 0.5\n"
                                "f 1/1 2/2 3/3\nf 2/2 4/4 3/5\n");
    const MeshArrays& a = c.arrays;
    ASSERT_EQ(a.positions.size(), 5u);
    ASSERT_EQ(a.texcoords.size(), 5u);
    EXPECT_EQ(a.texcoords[0], glm::vec2(0.25f, 0.5f));
    EXPECT_EQ(a.texcoords[1], glm::vec2(1.0f, 0.0f));
    EXPECT_EQ(a.texcoords[2], glm::vec2(0.0f, 1.0f));
    EXPECT_EQ(a.texcoords[3], glm::vec2(0.75f, 0.125f));
    EXPECT_EQ(a.texcoords[4], glm::vec2(0.5f, 0.5f));
    EXPECT_EQ(a.positions[4], a.positions[2]);
    EXPECT_EQ(a.triangles[1], glm::uvec3(1, 3, 4));
    // No vn: normals of the unsplit surface, equal on both sides of the seam.
    ASSERT_TRUE(c.normalsComputed);
    EXPECT_EQ(a.normals[4], a.normals[2]);
    EXPECT_EQ(parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5\nf 1/1 2/1 3/1\n").arrays.texcoords[0], glm::vec2(0.5f, 0.0f));
}

TEST(ObjReader, NegativeIndicesCountBackFromTheFace) {
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\nf -3/-2/-1 -2/-1/-1 -1/-1/-1\nv 5 5 5\nf -4 -3 -1\n");
    ASSERT_EQ(c.arrays.triangles.size(), 2u);
    EXPECT_EQ(c.arrays.positions[c.arrays.triangles[0].x], glm::vec3(0, 0, 0));
    EXPECT_EQ(c.arrays.texcoords[c.arrays.triangles[0].x], glm::vec2(0, 0));
    EXPECT_EQ(c.arrays.texcoords[c.arrays.triangles[0].y], glm::vec2(1, 0));
    EXPECT_EQ(c.arrays.positions[c.arrays.triangles[1].z], glm::vec3(5, 5, 5));
}

TEST(ObjReader, PolygonsFanAndRepeatedCornersDropAsBefore) {
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4 5\nf 1 2 2 3\nf 1 1 2\n");
    EXPECT_EQ(c.arrays.triangles, (std::vector<glm::uvec3>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 1, 2}}));
    EXPECT_EQ(c.faces, 2u);
    EXPECT_EQ(c.repeatedIndexTriangles, 1u);
}

TEST(ObjReader, ContinuationsCrlfCommentsAndIgnoredStatements) {
    const ObjContents c = parse("# c\r\nmtllib a.mtl b.mtl\r\no x\r\ng y\r\ns off\r\nv 0 0 0 1\r\nv 1 \\\r\n 0 0\r\nv 0 1 0\r\nvp 1\r\nl 1 2\r\nf 1 \\\n2 3\r\n");
    ASSERT_EQ(c.arrays.positions.size(), 3u);
    EXPECT_EQ(c.arrays.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(c.arrays.triangles.size(), 1u);
    EXPECT_EQ(c.materialLibraries, std::vector<std::string>{"a.mtl b.mtl"});
    // Line numbers count physical lines, also after a continuation.
    EXPECT_EQ(parseError("v 0 0 \\\n0\nv x 0 0\n"), "t.obj: line 3: vertex 'x' is not a float");
}

TEST(ObjReader, UsemtlGroupsBecomeSlotsInOrderOfFirstUse) {
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl b\nf 1 2 3\nusemtl a\nusemtl unused\nusemtl a\nf 1 2 3\nusemtl b\nf 3 2 1\n");
    EXPECT_EQ(c.arrays.materialNames, (std::vector<std::string>{"", "b", "a"}));
    EXPECT_EQ(c.arrays.materialSlots, (std::vector<std::uint32_t>{0, 1, 2, 1}));
}

TEST(ObjReader, SameArraysForAnyThreadCountAndChunkSize) {
    const std::string text = mixedObj(60);
    ObjContents reference;
    tbb::task_arena(1).execute([&] { reference = parse(text); });
    ASSERT_GT(reference.arrays.triangles.size(), 7000u);
    ASSERT_EQ(reference.arrays.materialNames.size(), 4u);
    for (const std::size_t chunk : {std::size_t(64), std::size_t(1000), std::size_t(4096)}) {
        for (const int threads : {1, 2, 4}) {
            ObjContents c;
            tbb::task_arena(threads).execute([&] { c = parse(text, chunk); });
            SCOPED_TRACE(std::to_string(chunk) + " bytes, " + std::to_string(threads) + " threads");
            EXPECT_TRUE(sameBytes(c.arrays.positions, reference.arrays.positions));
            EXPECT_TRUE(sameBytes(c.arrays.normals, reference.arrays.normals));
            EXPECT_TRUE(sameBytes(c.arrays.texcoords, reference.arrays.texcoords));
            EXPECT_TRUE(sameBytes(c.arrays.triangles, reference.arrays.triangles));
            EXPECT_TRUE(sameBytes(c.arrays.materialSlots, reference.arrays.materialSlots));
            EXPECT_EQ(c.arrays.materialNames, reference.arrays.materialNames);
            EXPECT_EQ(c.materialLibraries, reference.materialLibraries);
        }
    }
    // An error is the same (the first in the file) however the file is cut.
    const std::string bad = text + "v 1 nan 0\n" + "f 1 2 99999\n";
    for (const std::size_t chunk : {std::size_t(64), kObjChunkBytes})
        EXPECT_EQ(errorOf([&] { parse(bad, chunk); }), errorOf([&] { parse(bad); }));
    std::string early = text;
    early.insert(early.find("vt "), "f 1 2 /3\n");
    const std::string expected = errorOf([&] { parse(early); });
    EXPECT_NE(expected.find("face corner '/3' has no vertex index"), std::string::npos) << expected;
    EXPECT_EQ(errorOf([&] { parse(early, 64); }), expected);
}

TEST(ObjReader, MalformedLinesAreOneLineErrorsWithTheirLine) {
    EXPECT_EQ(parseError("v 0 0 0\nv 1 0\n"), "t.obj: line 2: vertex has fewer than three numbers");
    EXPECT_EQ(parseError("v 0 0 0\nv 1 0 nan\n"), "t.obj: line 2: vertex has a non-finite value (NaN or inf)");
    EXPECT_EQ(parseError("v 1e39 0 0\n"), "t.obj: line 1: vertex '1e39' is out of range for a float");
    EXPECT_EQ(parseError("vn 0 0 1.5x\n"), "t.obj: line 1: normal '1.5x' is not a float");
    EXPECT_EQ(parseError("vt\n"), "t.obj: line 1: texture coordinate has no numbers");
    EXPECT_EQ(parseError("v 0 0 0\nf 1/a 1 1\n"), "t.obj: line 2: face corner '1/a': 'a' is not an index");
    EXPECT_EQ(parseError("v 0 0 0\nf //1 1 1\n"), "t.obj: line 2: face corner '//1' has no vertex index");
    EXPECT_EQ(parseError("v 0 0 0\nf 1/1/1/1 1 1\n"), "t.obj: line 2: face corner '1/1/1/1' has more than three indices");
    EXPECT_EQ(parseError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n"),
              "t.obj: line 4: face 1 references texture coordinate 1, but the file has 0 texture coordinates");
    EXPECT_EQ(parseError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//-2\n"),
              "t.obj: line 5: face 1 references normal -2 (counting back from the face), but only 1 normals come before it");
    EXPECT_EQ(parseError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n"),
              "t.obj: line 5: face 1 has texture coordinate index 0 (OBJ counts texture coordinates from 1)");
    // Vertex numbers are checked before the other indices of the face.
    EXPECT_EQ(parseError("v 0 0 0\nf 1/1 2/1 3/1\n"), "t.obj: line 2: face 1 references vertex 2, but the file has 1 vertices");
}

TEST(ObjReader, NormalsOnSomeCornersOnlyAreAllComputed) {
    const ObjContents c = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 1 0\nf 1//1 2 3\n");
    EXPECT_TRUE(c.arrays.normals.empty());
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_EQ(c.warnings[0], "t.obj: 2 face corners have no normal; all normals computed from the faces");
}

TEST(ObjReader, MtlMaterialsColourTheSlots) {
    TempDir dir;
    writeText(dir.file("two.mtl"),
              "newmtl red\nKa 0.1 0 0\nKd 0.9 0.1 0.1\nKs 0.5 0.5 0.5\nNs 20\nd 0.75\nKe 0.2 0 0\nmap_Kd -clamp on tex/red.png\n"
              "newmtl blue\nKd 0.1 0.1 0.9\nTr 0.25\n");
    writeText(dir.file("extra.mtl"), "newmtl green\nKd 0 1 0\nnewmtl red\nKd 1 1 1\n");
    writeText(dir.file("m.obj"), "mtllib two.mtl extra.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\n"
                                 "usemtl green\nf 1 3 4\nusemtl nowhere\nf 1 4 2\n");
    const LoadedMesh loaded = loadMesh(dir.file("m.obj"));
    const TriangleMesh& mesh = *loaded.mesh;
    ASSERT_EQ(mesh.materialNames, (std::vector<std::string>{"red", "blue", "green", "nowhere"}));
    ASSERT_EQ(mesh.fileMaterials.size(), 4u);
    const Material& red = mesh.fileMaterials[0];
    EXPECT_EQ(red.diffuseColor, glm::vec3(0.9f, 0.1f, 0.1f));  // the first definition of "red" wins
    EXPECT_EQ(red.ambientColor, glm::vec3(0.1f, 0.0f, 0.0f));
    EXPECT_EQ(red.specularColor, glm::vec3(0.5f));
    EXPECT_EQ(red.shininess, 20.0f);
    EXPECT_EQ(red.opacity, 0.75f);
    EXPECT_EQ(red.emissionColor, glm::vec3(0.2f, 0.0f, 0.0f));
    EXPECT_EQ(red.diffuseTexture.path, dir.path() + "/tex/red.png");
    EXPECT_EQ(red.diffuseTexture.wrapS, TextureWrap::Clamp);
    EXPECT_EQ(red.diffuseTexture.wrapT, TextureWrap::Clamp);
    EXPECT_EQ(mesh.fileMaterials[1].diffuseColor, glm::vec3(0.1f, 0.1f, 0.9f));
    EXPECT_EQ(mesh.fileMaterials[1].opacity, 0.75f);  // 1 - Tr
    EXPECT_TRUE(mesh.fileMaterials[1].diffuseTexture.empty());
    EXPECT_EQ(mesh.fileMaterials[2].diffuseColor, glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.fileMaterials[3].diffuseColor, Material{}.diffuseColor);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], dir.file("m.obj") + ": usemtl nowhere is in no material library; the default material used");
}

TEST(ObjReader, AMissingOrUnreadableMtlIsAWarning) {
    TempDir dir;
    const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n";
    writeText(dir.file("missing.obj"), "mtllib gone.mtl\n" + body);
    LoadedMesh loaded = loadMesh(dir.file("missing.obj"));
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], dir.file("missing.obj") + ": mtllib gone.mtl: No such file or directory; default materials used");
    EXPECT_TRUE(loaded.mesh->fileMaterials.empty());
    writeText(dir.file("device.obj"), "mtllib /dev/zero\n" + body);
    loaded = loadMesh(dir.file("device.obj"));
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], dir.file("device.obj") + ": mtllib /dev/zero: not a regular file; default materials used");
    writeText(dir.file("binary.mtl"), std::string("newmtl a\0Kd 1 1 1\n", 19));
    writeText(dir.file("binary.obj"), "mtllib binary.mtl\n" + body);
    loaded = loadMesh(dir.file("binary.obj"));
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], dir.file("binary.obj") + ": mtllib binary.mtl: binary data, not a material library; default materials used");
}

TEST(ObjReader, FilesWithoutFacesOrVerticesAreRefused) {
    TempDir dir;
    writeText(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\np 1 2\n");
    EXPECT_EQ(errorOf([&] { loadMesh(dir.file("points.obj")); }), dir.file("points.obj") + ": has 2 vertices but no faces (points or lines only)");
    writeText(dir.file("none.obj"), "# nothing\n");
    EXPECT_EQ(errorOf([&] { loadMesh(dir.file("none.obj")); }), dir.file("none.obj") + ": the mesh is empty (no vertices)");
}

TEST(ObjReader, AByteOrderMarkKeepsTheFirstVertexAndEveryIndex) {
    const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\n";
    const ObjContents plain = parse(body);
    const ObjContents marked = parse("\xEF\xBB\xBF" + body);
    ASSERT_EQ(marked.arrays.positions.size(), 4u);
    EXPECT_TRUE(sameBytes(marked.arrays.positions, plain.arrays.positions));
    EXPECT_TRUE(sameBytes(marked.arrays.triangles, plain.arrays.triangles));
    EXPECT_EQ(marked.arrays.positions[0], glm::vec3(0.0f));
    // Line numbers are the file's: the mark is on line 1.
    EXPECT_EQ(parseError("\xEF\xBB\xBFv 0 0 0\nv 1 0\n"), "t.obj: line 2: vertex has fewer than three numbers");
    TempDir dir;
    writeText(dir.file("m.obj"), "\xEF\xBB\xBF" + body);
    EXPECT_EQ(loadMesh(dir.file("m.obj")).mesh->positions.size(), 4u);
}

TEST(ObjReader, AnIndexTooLargeIsQuotedAsTheFileWritesIt) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";
    EXPECT_EQ(parseError(tri + "f 1 2 99999999999999999999\n"),
              "t.obj: line 6: face 1 references vertex 99999999999999999999, but the file has 3 vertices");
    EXPECT_EQ(parseError(tri + "f 1/1 2/1 3/1099511627777\n"),
              "t.obj: line 6: face 1 references texture coordinate 1099511627777, but the file has 1 texture coordinates");
    EXPECT_EQ(parseError(tri + "f 1//1 2//1 3//-123456789012345678901234567890\n"),
              "t.obj: line 6: face 1 references normal -123456789012345678901234567890 (counting back from the face), but only 1 normals "
              "come before it");
    const std::string digits(300, '7');
    EXPECT_EQ(parseError(tri + "f 1 2 " + digits + "\n"),
              "t.obj: line 6: face 1 references vertex " + digits.substr(0, 40) + "..., but the file has 3 vertices");
}
