// The MTL step of the OBJ reader on hostile libraries: many materials (de-duplicated by name in
// linear time, first definition winning, read in pieces that give what one read gives), a library
// named twice, a UTF-8 byte-order mark.
#include <sstream>

#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include "tests/support/test_support.hpp"
#include "toon/mesh/obj/mtl_pieces.hpp"
#include "toon/mesh/obj/obj_materials.hpp"
#include <celray/mesh_loader.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

const char* kTriangles = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";

// Material i has Kd (i / n, 0.5, 0.25); every name is defined twice, the second time white.
std::string manyMaterials(int n) {
    std::ostringstream s;
    for (int copy = 0; copy < 2; ++copy)
        for (int i = 0; i < n; ++i) s << "newmtl m" << i << "\nKd " << (copy ? 1.0 : double(i) / n) << " 0.5 0.25\n";
    return s.str();
}

}  // namespace

TEST(ObjMaterials, ManyMaterialsAreDeduplicatedByNameFirstDefinitionWinning) {
    const int n = 50000;
    NamedMaterials known;
    readMtlText(manyMaterials(n), "", known);
    ASSERT_EQ(known.names.size(), std::size_t(n));
    ASSERT_EQ(known.materials.size(), std::size_t(n));
    ASSERT_EQ(known.indexOf.size(), std::size_t(n));
    for (int i : {0, 1, n / 2, n - 1}) {
        const std::size_t at = known.indexOf.at("m" + std::to_string(i));
        EXPECT_EQ(known.names[at], "m" + std::to_string(i));
        EXPECT_EQ(known.materials[at].diffuseColor, glm::vec3(float(double(i) / n), 0.5f, 0.25f));
    }

    TempDir dir;
    writeText(dir.file("many.mtl"), manyMaterials(n));
    writeText(dir.file("m.obj"), std::string("mtllib many.mtl\n") + kTriangles + "usemtl m49999\nf 1 2 3\nusemtl m7\nf 2 4 3\n");
    const LoadedMesh loaded = loadMesh(dir.file("m.obj"));
    EXPECT_TRUE(loaded.warnings.empty());
    ASSERT_EQ(loaded.mesh->fileMaterials.size(), 2u);
    EXPECT_EQ(loaded.mesh->fileMaterials[0].diffuseColor, glm::vec3(float(49999.0 / n), 0.5f, 0.25f));
    EXPECT_EQ(loaded.mesh->fileMaterials[1].diffuseColor, glm::vec3(float(7.0 / n), 0.5f, 0.25f));
}

TEST(ObjMaterials, ALibraryNamedTwiceIsReadOnceWithoutAWarning) {
    TempDir dir;
    writeText(dir.file("a.mtl"), "newmtl red\nKd 1 0 0\n");
    writeText(dir.file("b.mtl"), "newmtl blue\nKd 0 0 1\n");
    const std::string faces = "usemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\n";
    for (const char* libraries : {"mtllib a.mtl\nmtllib a.mtl b.mtl\n", "mtllib a.mtl a.mtl b.mtl\n", "mtllib a.mtl ./a.mtl b.mtl b.mtl\n"}) {
        SCOPED_TRACE(libraries);
        writeText(dir.file("m.obj"), libraries + std::string(kTriangles) + faces);
        const LoadedMesh loaded = loadMesh(dir.file("m.obj"));
        EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
        ASSERT_EQ(loaded.mesh->fileMaterials.size(), 2u);
        EXPECT_EQ(loaded.mesh->fileMaterials[0].diffuseColor, glm::vec3(1, 0, 0));
        EXPECT_EQ(loaded.mesh->fileMaterials[1].diffuseColor, glm::vec3(0, 0, 1));
    }
    // A library that really defines nothing still says so, once.
    writeText(dir.file("empty.mtl"), "# nothing\n");
    writeText(dir.file("e.obj"), "mtllib empty.mtl empty.mtl a.mtl\n" + std::string(kTriangles) + "usemtl red\nf 1 2 3\n");
    const LoadedMesh loaded = loadMesh(dir.file("e.obj"));
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], dir.file("e.obj") + ": mtllib empty.mtl: defines no materials; default materials used");
}

TEST(ObjMaterials, AByteOrderMarkDoesNotHideTheFirstMaterial) {
    NamedMaterials known;
    readMtlText("\xEF\xBB\xBFnewmtl first\nKd 0 1 0\nnewmtl second\nKd 0 0 1\n", "", known);
    ASSERT_EQ(known.names, (std::vector<std::string>{"first", "second"}));
    EXPECT_EQ(known.materials[0].diffuseColor, glm::vec3(0, 1, 0));
}

namespace {

std::vector<tinyobj::material_t> tinyobjMaterials(const std::string& text) {
    std::map<std::string, int> byName;
    std::vector<tinyobj::material_t> read;
    std::string warning, error;
    std::istringstream in(text);
    tinyobj::LoadMtl(&byName, &read, &in, &warning, &error);
    return read;
}

}  // namespace

// Cut every 2 materials, the pieces give the materials of one read: names, values, textures, and the
// 0.6 grey a map_Kd without Kd gets only before the library's first Kd.
TEST(ObjMaterials, PiecesGiveWhatOneReadGives) {
    const std::string text =
        "# head\nKa 1 1 1\nnewmtl a\nmap_Kd a.png\n  newmtl\tb\r\nd 0.5\rTr 0.5\nnewmtl c\nmap_Kd c.png\n"
        "newmtl \t\nKd 0.1 0.2 0.3\nnewmtl d\nmap_Kd d.png\nnewmtl e\r\nmap_Kd e.png\nnewmtl f\nKd\t1 0 0\n"
        "newmtl\nnewmtl g\nNs 5\nnewmtl h\nmap_Kd h.png\n";
    const std::vector<tinyobj::material_t> whole = tinyobjMaterials(text);
    const std::vector<std::string> pieces = mtlPieces(text, 2);
    ASSERT_EQ(pieces.size(), 4u);
    std::vector<tinyobj::material_t> joined;
    for (const std::string& piece : pieces)
        for (const tinyobj::material_t& m : tinyobjMaterials(piece)) joined.push_back(m);
    ASSERT_EQ(joined.size(), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) {
        SCOPED_TRACE(whole[i].name);
        EXPECT_EQ(joined[i].name, whole[i].name);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(joined[i].diffuse[k], whole[i].diffuse[k]);
            EXPECT_EQ(joined[i].ambient[k], whole[i].ambient[k]);
        }
        EXPECT_EQ(joined[i].dissolve, whole[i].dissolve);
        EXPECT_EQ(joined[i].shininess, whole[i].shininess);
        EXPECT_EQ(joined[i].diffuse_texname, whole[i].diffuse_texname);
    }
    EXPECT_EQ(whole[0].diffuse[0], 0.6f);  // "a": map_Kd before any Kd
    EXPECT_EQ(whole[4].name, "e");
    EXPECT_EQ(whole[4].diffuse[0], 0.0f);  // "e", in the third piece: a Kd came before
    EXPECT_EQ(mtlPieces(text, 100), std::vector<std::string>{text});
}

TEST(ObjMaterials, ThousandsOfBrokenMaterialsAreAFewWarnings) {
    TempDir dir;
    std::ostringstream mtl;
    for (int i = 0; i < 3000; ++i) mtl << "newmtl m" << i << "\nKd 1e999 0 0\n";
    writeText(dir.file("broken.mtl"), mtl.str());
    writeText(dir.file("m.obj"), std::string("mtllib broken.mtl\n") + kTriangles + "usemtl m2\nf 1 2 3\n");
    const LoadedMesh loaded = loadMesh(dir.file("m.obj"));
    ASSERT_EQ(loaded.warnings.size(), 6u);
    EXPECT_EQ(loaded.warnings[0], dir.file("m.obj") + ": material m0 has a non-finite value; the default material used");
    EXPECT_EQ(loaded.warnings[5], dir.file("m.obj") + ": 2995 more materials have a non-finite value; the default material used for them");
    EXPECT_EQ(loaded.mesh->fileMaterials.at(0).diffuseColor, Material{}.diffuseColor);
}
