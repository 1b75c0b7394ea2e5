// Each mesh format on a small file, through the same OpenMesh readers users' files go through.
#include <cmath>
#include <cstdint>
#include <fstream>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include "toon/mesh/repair/vertex_normals.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

// A unit cube as 6 quads, wound outward.
const char* kCubeObj =
    "# cube\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

const char* kCubeOff =
    "OFF\n8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

const char* kTriangleStlAscii =
    "solid t\n"
    " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\n"
    " facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n  endloop\n endfacet\n"
    "endsolid t\n";

void writeBinaryStl(const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "binary stl written by the celray tests";
    out.write(header, 80);
    const std::uint32_t count = 2;
    out.write(reinterpret_cast<const char*>(&count), 4);
    const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& t : tris) {
        out.write(reinterpret_cast<const char*>(t), sizeof t);
        const std::uint16_t attributes = 0;
        out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
}

double signedVolume(const TriangleMesh& mesh) { return mesh.stats.signedVolume; }

}  // namespace

TEST(MeshLoader, ObjQuadsAreTriangulatedAndNormalsComputed) {
    TempDir dir;
    writeText(dir.file("cube.obj"), kCubeObj);
    const LoadedMesh loaded = loadMesh(dir.file("cube.obj"));
    const TriangleMesh& mesh = *loaded.mesh;
    EXPECT_EQ(mesh.vertexCount(), 8u);
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_EQ(mesh.stats.inputFaces, 6u);
    EXPECT_FALSE(mesh.stats.normalsFromFile);
    EXPECT_TRUE(mesh.stats.closed);
    EXPECT_NEAR(signedVolume(mesh), 1.0, 1e-6);
    // A cube corner's normal by OpenMesh's rule: the normalised sum of its three (two triangles on
    // one face share a normal, so the face counts twice where both triangles touch the corner).
    for (const glm::vec3& n : mesh.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
    EXPECT_TRUE(loaded.warnings.empty());
}

TEST(MeshLoader, ObjNormalsFromFileAreUsed) {
    TempDir dir;
    writeText(dir.file("tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 0 0 2\nvn 0 0 2\nf 1//1 2//2 3//3\n");
    const LoadedMesh loaded = loadMesh(dir.file("tri.obj"));
    ASSERT_EQ(loaded.mesh->triangleCount(), 1u);
    EXPECT_TRUE(loaded.mesh->stats.normalsFromFile);
    EXPECT_EQ(loaded.mesh->normals[0], glm::vec3(0, 0, 1));  // renormalised
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_NE(loaded.warnings[0].find("renormalised"), std::string::npos);
}

TEST(MeshLoader, OffPolygons) {
    TempDir dir;
    writeText(dir.file("cube.off"), kCubeOff);
    const LoadedMesh loaded = loadMesh(dir.file("cube.off"));
    EXPECT_EQ(loaded.mesh->triangleCount(), 12u);
    EXPECT_TRUE(loaded.mesh->stats.closed);
    EXPECT_NEAR(loaded.mesh->stats.signedVolume, 1.0, 1e-6);
}

TEST(MeshLoader, PlyBinaryAndAsciiWithNormals) {
    TempDir dir;
    const TriangleMesh sphere = makeSphere(glm::vec3(0), 1.0f, 16, 8);
    for (bool binary : {true, false}) {
        const std::string path = dir.file(binary ? "b.ply" : "a.ply");
        writePly(path, sphere, binary);
        const LoadedMesh loaded = loadMesh(path);
        EXPECT_EQ(loaded.mesh->vertexCount(), sphere.vertexCount());
        EXPECT_EQ(loaded.mesh->triangleCount(), sphere.triangleCount());
        EXPECT_TRUE(loaded.mesh->stats.normalsFromFile);
        EXPECT_TRUE(loaded.mesh->stats.closed);
        EXPECT_GT(loaded.mesh->stats.signedVolume, 0.0);
        for (std::size_t i = 0; i < sphere.vertexCount(); ++i) {
            EXPECT_NEAR(glm::distance(loaded.mesh->positions[i], sphere.positions[i]), 0.0f, binary ? 0.0f : 1e-5f);
            EXPECT_NEAR(glm::distance(loaded.mesh->normals[i], sphere.normals[i]), 0.0f, binary ? 0.0f : 1e-5f);
        }
    }
}

TEST(MeshLoader, StlAsciiAndBinaryShareVertices) {
    TempDir dir;
    writeText(dir.file("a.stl"), kTriangleStlAscii);
    writeBinaryStl(dir.file("b.stl"));
    for (const char* name : {"a.stl", "b.stl"}) {
        const LoadedMesh loaded = loadMesh(dir.file(name));
        EXPECT_EQ(loaded.mesh->triangleCount(), 2u) << name;
        EXPECT_EQ(loaded.mesh->vertexCount(), 4u) << name;  // OpenMesh merges STL's repeated corners
        for (const glm::vec3& n : loaded.mesh->normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f) << name;
    }
}

TEST(MeshLoader, ComputedNormalsMatchOpenMeshUpdateNormals) {
    // The documented rule: celray's normals are those OpenMesh's update_normals() gives.
    TempDir dir;
    TriangleMesh torus = makeTorus(glm::vec3(0.3f, -0.2f, 0.1f), 1.0f, 0.35f, 40, 17);
    for (glm::vec3& p : torus.positions) p *= glm::vec3(1.0f, 0.6f, 1.3f);  // not a surface of revolution any more
    const std::string path = dir.file("torus.ply");
    writePly(path, torus, true);

    MeshLoadOptions options;
    options.recomputeNormals = true;
    const LoadedMesh loaded = loadMesh(path, options);

    OpenMesh::TriMesh_ArrayKernelT<> reference;
    reference.request_vertex_normals();
    reference.request_face_normals();
    ASSERT_TRUE(OpenMesh::IO::read_mesh(reference, path));
    reference.update_normals();
    ASSERT_EQ(reference.n_vertices(), loaded.mesh->vertexCount());
    for (const auto vh : reference.vertices()) {
        const auto n = reference.normal(vh);
        const glm::vec3 mine = loaded.mesh->normals[std::size_t(vh.idx())];
        EXPECT_NEAR(mine.x, n[0], 2e-6f);
        EXPECT_NEAR(mine.y, n[1], 2e-6f);
        EXPECT_NEAR(mine.z, n[2], 2e-6f);
    }
}

TEST(MeshLoader, DegenerateTrianglesAreDroppedCountedAndWarned) {
    TempDir dir;
    writeText(dir.file("d.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 1 2 4\nf 2 4 5\n");
    const LoadedMesh loaded = loadMesh(dir.file("d.obj"));
    EXPECT_EQ(loaded.mesh->triangleCount(), 1u);
    EXPECT_EQ(loaded.mesh->stats.droppedDegenerate, 2u);
    ASSERT_FALSE(loaded.warnings.empty());
    EXPECT_NE(loaded.warnings[0].find("dropped 2 zero-area triangles"), std::string::npos);
}

TEST(MeshLoader, InwardWoundClosedMeshIsWarnedAndFlipFixesIt) {
    TempDir dir;
    std::string inward = kCubeOff;
    // Reverse each face's winding: "4 a b c d" -> "4 d c b a".
    inward = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
             "4 1 2 3 0\n4 7 6 5 4\n4 4 5 1 0\n4 5 6 2 1\n4 6 7 3 2\n4 7 4 0 3\n";
    writeText(dir.file("in.off"), inward);
    const LoadedMesh loaded = loadMesh(dir.file("in.off"));
    EXPECT_LT(loaded.mesh->stats.signedVolume, 0.0);
    bool warned = false;
    for (const auto& w : loaded.warnings) warned |= w.find("--flip-normals") != std::string::npos;
    EXPECT_TRUE(warned);

    MeshLoadOptions flip;
    flip.flipNormals = true;
    const LoadedMesh flipped = loadMesh(dir.file("in.off"), flip);
    EXPECT_GT(flipped.mesh->stats.signedVolume, 0.0);
    for (const auto& w : flipped.warnings) EXPECT_EQ(w.find("--flip-normals"), std::string::npos) << w;
}

namespace {
std::string loadError(const std::string& path) {
    try {
        loadMesh(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(MeshLoader, ObjFaceIndicesAreCheckedInTheFilesOwnNumbersWithTheLine) {
    TempDir dir;
    const std::string cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    writeText(dir.file("a.obj"), "# a cube's vertices\n" + cube + "f 1 2 3\n\nf 1 2 9\n");
    EXPECT_EQ(loadError(dir.file("a.obj")), dir.file("a.obj") + ": line 12: face 2 references vertex 9, but the file has 8 vertices");
    writeText(dir.file("b.obj"), cube + "f 1/1/1 2/2/2 12/3/3\n");
    EXPECT_EQ(loadError(dir.file("b.obj")), dir.file("b.obj") + ": line 9: face 1 references vertex 12, but the file has 8 vertices");
    writeText(dir.file("c.obj"), "v 0 0 0\nv 1 0 0\nf 0 1 2\nv 0 1 0\n");
    EXPECT_EQ(loadError(dir.file("c.obj")), dir.file("c.obj") + ": line 3: face 1 has vertex index 0 (OBJ counts vertices from 1)");
    // A negative index counts back from the face's line, as the reader resolves it.
    writeText(dir.file("d.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\nv 5 5 5\n");
    EXPECT_EQ(loadError(dir.file("d.obj")),
              dir.file("d.obj") + ": line 4: face 1 references vertex -4 (counting back from the face), but only 3 vertices come before it");
    writeText(dir.file("e.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n");
    EXPECT_EQ(loadError(dir.file("e.obj")), dir.file("e.obj") + ": line 4: face 1 references vertex 99999999999, but the file has 3 vertices");
    // Faces may come before the vertices they use, and negative indices inside the range load.
    writeText(dir.file("f.obj"), "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
    EXPECT_EQ(loadMesh(dir.file("f.obj")).mesh->triangleCount(), 2u);
}

TEST(MeshLoader, PlyAndOffIndexErrorsUseTheirZeroBasedNumbers) {
    TempDir dir;
    writeText(dir.file("a.off"), "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n");
    EXPECT_EQ(loadError(dir.file("a.off")),
              dir.file("a.off") + ": face 1 (counting from 0) references vertex 3, but the file has 3 vertices (0 to 2)");
    writeText(dir.file("a.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                 "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    EXPECT_EQ(loadError(dir.file("a.ply")),
              dir.file("a.ply") + ": face 0 (counting from 0) references vertex 5, but the file has 3 vertices (0 to 2)");
}

TEST(MeshLoader, ErrorsNameTheFile) {
    TempDir dir;
    auto expectError = [&](const std::string& path, const std::string& fragment) {
        try {
            loadMesh(path);
            ADD_FAILURE() << path << " loaded";
        } catch (const Error& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
            EXPECT_NE(what.find(fragment), std::string::npos) << what;
            EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
        }
    };
    expectError(dir.file("missing.obj"), "cannot open");
    writeText(dir.file("x.xyz"), "1 2 3\n");
    expectError(dir.file("x.xyz"), "unknown mesh format");
    TriangleMesh nanMesh = makeSphere(glm::vec3(0), 1.0f, 8, 4);
    nanMesh.positions[3].y = std::nanf("");
    writePly(dir.file("nan.ply"), nanMesh, true);
    expectError(dir.file("nan.ply"), "vertex 3 has a non-finite coordinate");
    nanMesh.positions[3].y = INFINITY;
    writePly(dir.file("inf.ply"), nanMesh, true);
    expectError(dir.file("inf.ply"), "non-finite");
    writeText(dir.file("nan.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    expectError(dir.file("nan.obj"), "line 2: vertex has a non-finite value");
    writeText(dir.file("points.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectError(dir.file("points.obj"), "no faces");
    writeText(dir.file("range.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
    expectError(dir.file("range.off"), "");
    writeText(dir.file("broken.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nend_header\n\x01\x02");
    expectError(dir.file("broken.ply"), "");
}

// A UTF-8 byte-order mark before the header of each text format celray reads: the same mesh as
// without it (the readers would not know "OFF", "ply" or "solid" behind it, and OBJ lost its first "v").
TEST(MeshLoader, AByteOrderMarkBeforeATextHeaderIsSkipped) {
    TempDir dir;
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
    const std::pair<const char*, std::string> files[] = {
        {"m.obj", kCubeObj}, {"m.off", kCubeOff}, {"m.ply", ply}, {"m.stl", kTriangleStlAscii}};
    for (const auto& [name, text] : files) {
        SCOPED_TRACE(name);
        writeText(dir.file(std::string("plain_") + name), text);
        writeText(dir.file(std::string("marked_") + name), "\xEF\xBB\xBF" + text);
        const LoadedMesh plain = loadMesh(dir.file(std::string("plain_") + name));
        const LoadedMesh marked = loadMesh(dir.file(std::string("marked_") + name));
        EXPECT_TRUE(marked.warnings.empty());
        EXPECT_EQ(marked.mesh->positions, plain.mesh->positions);
        EXPECT_EQ(marked.mesh->triangles, plain.mesh->triangles);
        EXPECT_EQ(marked.mesh->normals, plain.mesh->normals);
    }
}
