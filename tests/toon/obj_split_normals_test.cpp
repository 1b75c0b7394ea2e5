// Normals computed from the faces of an OBJ whose corners split positions into several vertices by
// their normal or texture indices alone: every copy of a position gets the position's normal (the
// faces around the position summed, as OpenMesh and Blender compute it), bit for bit that of the
// same surface written without the split; auto smooth keeps its creases; unsplit meshes keep
// computeVertexNormals' bits.
#include <array>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/mesh/repair/vertex_normals.hpp"
#include <celray/mesh_loader.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A bumpy n x n grid of quads. `corner` writes face k's corner at position p (1-based).
std::string grid(int n, const std::string& extra, const std::function<std::string(int p, int k)>& corner) {
    std::ostringstream s;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) s << "v " << x << ' ' << y << ' ' << ((x * 7 + y * 3) % 5) * 0.3 << '\n';
    s << extra;
    for (int y = 0, k = 0; y < n; ++y)
        for (int x = 0; x < n; ++x, ++k) {
            const int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
            s << "f " << corner(a, k) << ' ' << corner(b, k) << ' ' << corner(c, k) << ' ' << corner(d, k) << '\n';
        }
    return s.str();
}

constexpr int kN = 6;

// One "vn" or "vt" per face: every interior position is split into four vertices.
std::string perFace(const char* statement, int count) {
    std::ostringstream s;
    for (int k = 0; k < count; ++k) s << statement << (statement[1] == 'n' ? " 0 0 1\n" : " 0.5 0.5\n");
    return s.str();
}

LoadedMesh load(const std::string& text, MeshLoadOptions options = {}) {
    TempDir dir;
    writeText(dir.file("m.obj"), text);
    LoadedMesh loaded = loadMesh(dir.file("m.obj"), options);
    completeMeshAnalysis(loaded);
    return loaded;
}

// Every vertex's normal is the one the unsplit mesh gives its position, to the bit.
void expectPositionNormals(const TriangleMesh& split, const TriangleMesh& plain) {
    ASSERT_GT(split.positions.size(), plain.positions.size());  // the corners did split positions
    ASSERT_EQ(split.normals.size(), split.positions.size());
    for (std::size_t v = 0; v < split.positions.size(); ++v) {
        std::size_t p = 0;
        while (p < plain.positions.size() && plain.positions[p] != split.positions[v]) ++p;
        ASSERT_LT(p, plain.positions.size());
        EXPECT_EQ(split.normals[v], plain.normals[p]) << "vertex " << v << " at position " << p;
    }
}

}  // namespace

TEST(ObjSplitNormals, CopiesSplitOnlyByNormalOrTextureIndexShareTheirPositionsNormal) {
    const int faces = kN * kN;
    const std::string plainText = grid(kN, "", [](int p, int) { return std::to_string(p); });
    const LoadedMesh plain = load(plainText);
    EXPECT_EQ(plain.mesh->normals, computeVertexNormals(plain.mesh->positions, plain.mesh->triangles));

    // Split by normal index, one normal zero: the file's normals are discarded and recomputed.
    std::string normals = perFace("vn", faces);
    normals.replace(normals.find("0 0 1"), 5, "0 0 0");
    const auto byNormal = [](int p, int k) { return std::to_string(p) + "//" + std::to_string(k + 1); };
    const LoadedMesh broken = load(grid(kN, normals, byNormal));
    ASSERT_FALSE(broken.warnings.empty());
    expectPositionNormals(*broken.mesh, *plain.mesh);

    // Valid normals, split by normal index, --recompute-normals; then deferred, the same.
    for (const bool deferred : {false, true}) {
        MeshLoadOptions options;
        options.recomputeNormals = true;
        options.deferAnalysis = deferred;
        expectPositionNormals(*load(grid(kN, perFace("vn", faces), byNormal), options).mesh, *plain.mesh);
        // Split by texture index and normal index together, and by texture index alone.
        const auto byBoth = [](int p, int k) { return std::to_string(p) + "/" + std::to_string(k + 1) + "/" + std::to_string(k + 1); };
        expectPositionNormals(*load(grid(kN, perFace("vn", faces) + perFace("vt", faces), byBoth), options).mesh, *plain.mesh);
        const auto byTexture = [](int p, int k) { return std::to_string(p) + "/" + std::to_string(k + 1); };
        expectPositionNormals(*load(grid(kN, perFace("vt", faces), byTexture), options).mesh, *plain.mesh);
        expectPositionNormals(*load(grid(kN, perFace("vt", faces), byTexture)).mesh, *plain.mesh);
    }
}

TEST(ObjSplitNormals, FileNormalsThatAreKeptAndAutoSmoothCreasesStay) {
    const int faces = kN * kN;
    const auto byNormal = [](int p, int k) { return std::to_string(p) + "//" + std::to_string(k + 1); };
    const std::string split = grid(kN, perFace("vn", faces), byNormal);
    const LoadedMesh kept = load(split);
    for (const glm::vec3& n : kept.mesh->normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // the file's, flat

    // Auto smooth decides the creases from the angles, whatever split the file wrote.
    MeshLoadOptions smooth;
    smooth.smoothAngle = 10.0f;
    const LoadedMesh fromSplit = load(split, smooth);
    const LoadedMesh fromPlain = load(grid(kN, "", [](int p, int) { return std::to_string(p); }), smooth);
    // The same (position, normal) pairs, in whatever vertex order each file's numbering gives.
    const auto pairs = [](const TriangleMesh& m) {
        std::set<std::array<float, 6>> out;
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            out.insert({m.positions[v].x, m.positions[v].y, m.positions[v].z, m.normals[v].x, m.normals[v].y, m.normals[v].z});
        return out;
    };
    EXPECT_EQ(pairs(*fromSplit.mesh), pairs(*fromPlain.mesh));
    std::size_t creased = 0;  // copies of one position that auto smooth left with different normals
    for (std::size_t a = 0; a < fromSplit.mesh->positions.size(); ++a)
        for (std::size_t b = a + 1; b < fromSplit.mesh->positions.size(); ++b)
            creased += fromSplit.mesh->positions[a] == fromSplit.mesh->positions[b] && fromSplit.mesh->normals[a] != fromSplit.mesh->normals[b];
    EXPECT_GT(creased, 0u);
}
