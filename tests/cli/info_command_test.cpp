// `celray info MESH` on small files written here, whose counts are known by hand: the text and the
// JSON say the same, split vertices are welded, and a bad file or option is one clear error.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

// A cube of side 2 centred at the origin, wound outward, each face with its own four vertices
// (as a flat-shaded cube is exported): 24 vertices, 8 positions.
std::string splitCubeObj() {
    const char* faces[6][4] = {{"-1 -1 -1", "-1 1 -1", "1 1 -1", "1 -1 -1"}, {"-1 -1 1", "1 -1 1", "1 1 1", "-1 1 1"},
                               {"-1 -1 -1", "1 -1 -1", "1 -1 1", "-1 -1 1"}, {"-1 1 -1", "-1 1 1", "1 1 1", "1 1 -1"},
                               {"-1 -1 -1", "-1 -1 1", "-1 1 1", "-1 1 -1"}, {"1 -1 -1", "1 1 -1", "1 1 1", "1 -1 1"}};
    std::string text;
    for (int f = 0; f < 6; ++f) {
        for (const char* corner : faces[f]) text += std::string("v ") + corner + "\n";
        const int base = 4 * f + 1;
        text += "f " + std::to_string(base) + " " + std::to_string(base + 1) + " " + std::to_string(base + 2) + " " +
                std::to_string(base + 3) + "\n";
    }
    return text;
}

bool hasLine(const Outcome& r, const std::string& line) {
    for (const std::string& l : r.lines())
        if (l == line) return true;
    return false;
}

nlohmann::json infoJson(const std::string& arguments) {
    // stdout only: the JSON object and nothing else.
    const Outcome r = runShell("\"$CELRAY\" info " + arguments + " --json 2>/dev/null");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return nlohmann::json::parse(r.output);
}

}  // namespace

TEST(InfoCommand, PrintsTheCountsOfASplitCube) {
    TempDir dir;
    const std::string path = dir.file("cube.obj");
    writeText(path, splitCubeObj());
    const Outcome r = runCelray("info " + path);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "file                " + path)) << r.output;
    EXPECT_TRUE(hasLine(r, "vertices            24 as stored, 8 welded by position")) << r.output;
    EXPECT_TRUE(hasLine(r, "triangles           12")) << r.output;
    EXPECT_TRUE(hasLine(r, "edges               18")) << r.output;
    EXPECT_TRUE(hasLine(r, "border edges        0")) << r.output;
    EXPECT_TRUE(hasLine(r, "non-manifold edges  0")) << r.output;
    EXPECT_TRUE(hasLine(r, "crease edges        12 (face normals more than 30 degrees apart)")) << r.output;
    EXPECT_TRUE(hasLine(r, "closed              yes")) << r.output;
    EXPECT_TRUE(hasLine(r, "signed volume       8")) << r.output;
    EXPECT_TRUE(hasLine(r, "bounds              -1 -1 -1 to 1 1 1")) << r.output;

    const Outcome wide = runCelray("info " + path + " --crease-angle 91");
    EXPECT_TRUE(hasLine(wide, "crease edges        0 (face normals more than 91 degrees apart)")) << wide.output;
}

TEST(InfoCommand, JsonHoldsTheSameNumbers) {
    TempDir dir;
    const std::string path = dir.file("cube.obj");
    writeText(path, splitCubeObj());
    const nlohmann::json info = infoJson(path + " --crease-angle 89.5");
    EXPECT_EQ(info["file"], path);
    EXPECT_EQ(info["vertices"], 24);
    EXPECT_EQ(info["weldedVertices"], 8);
    EXPECT_EQ(info["triangles"], 12);
    EXPECT_EQ(info["edges"], 18);
    EXPECT_EQ(info["borderEdges"], 0);
    EXPECT_EQ(info["nonManifoldEdges"], 0);
    EXPECT_EQ(info["creaseEdges"], 12);
    EXPECT_EQ(info["creaseAngle"], 89.5);
    EXPECT_EQ(info["windingFlipEdges"], 0);
    EXPECT_EQ(info["closed"], true);
    EXPECT_EQ(info["signedVolume"], 8.0);
    EXPECT_EQ(info["bounds"]["min"], nlohmann::json::array({-1.0, -1.0, -1.0}));
    EXPECT_EQ(info["bounds"]["max"], nlohmann::json::array({1.0, 1.0, 1.0}));
}

TEST(InfoCommand, OpenAndNonManifoldMeshes) {
    TempDir dir;
    // A 2 x 1 strip of squares: 6 vertices, 4 triangles, 9 edges, 6 on the border.
    writeText(dir.file("strip.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 5 4\nf 2 3 6 5\n");
    const nlohmann::json strip = infoJson(dir.file("strip.obj"));
    EXPECT_EQ(strip["edges"], 9);
    EXPECT_EQ(strip["borderEdges"], 6);
    EXPECT_EQ(strip["creaseEdges"], 0);
    EXPECT_EQ(strip["closed"], false);
    // Three triangles on the edge from vertex 1 to vertex 2.
    writeText(dir.file("fin.obj"), "v 0 0 0\nv 0 1 0\nv 1 0 0\nv -1 0 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
    const nlohmann::json fin = infoJson(dir.file("fin.obj"));
    EXPECT_EQ(fin["nonManifoldEdges"], 1);
    EXPECT_EQ(fin["borderEdges"], 6);
    EXPECT_EQ(fin["closed"], false);
    const Outcome text = runCelray("info " + dir.file("fin.obj"));
    EXPECT_TRUE(hasLine(text, "closed              no")) << text.output;
    EXPECT_TRUE(hasLine(text, "non-manifold edges  1")) << text.output;
}

TEST(InfoCommand, ABadFileIsOneLineNamingItAndExitOne) {
    TempDir dir;
    const std::string missing = dir.file("missing.obj");
    const Outcome none = runCelray("info " + missing);
    EXPECT_EQ(none.exitCode, 1) << none.output;
    ASSERT_EQ(none.lines().size(), 1u) << none.output;
    EXPECT_EQ(none.lines()[0].rfind("celray: " + missing + ": ", 0), 0u) << none.output;

    const std::string garbage = dir.file("garbage.ply");
    writeText(garbage, "this is not a mesh\n");
    const Outcome bad = runCelray("info " + garbage);
    EXPECT_EQ(bad.exitCode, 1) << bad.output;
    ASSERT_EQ(bad.lines().size(), 1u) << bad.output;
    EXPECT_EQ(bad.lines()[0].rfind("celray: " + garbage + ": ", 0), 0u) << bad.output;
}

TEST(InfoCommand, ACreaseAngleOutOfRangeIsAUsageError) {
    TempDir dir;
    writeText(dir.file("cube.obj"), splitCubeObj());
    for (const std::string angle : {"200", "-5", "nan"}) {
        const Outcome r = runCelray("info " + dir.file("cube.obj") + " --crease-angle " + angle);
        EXPECT_EQ(r.exitCode, 2) << r.output;
        // NaN is refused where every float option's value is parsed, before the command's range.
        const std::string expected = angle == "nan" ? "a finite number" : "degrees from 0 to 180";
        EXPECT_EQ(r.lines(), (std::vector<std::string>{"celray: --crease-angle " + angle + ": expected " + expected,
                                                       "try: celray info --help"}))
            << r.output;
    }
    const Outcome missing = runCelray("info");
    EXPECT_EQ(missing.exitCode, 2) << missing.output;
    EXPECT_EQ(missing.lines(), (std::vector<std::string>{"celray: info: the mesh argument is required", "try: celray info --help"}))
        << missing.output;
}

TEST(InfoCommand, ListsAnObjsMaterialsAndTextureCoordinates) {
    TempDir dir;
    writeText(dir.file("m.mtl"), "newmtl red\nKd 1 0 0\nmap_Kd red.png\nnewmtl blue\nKd 0 0 1\n");
    writeText(dir.file("m.obj"), "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
                                 "usemtl red\nf 1/1 2/2 3/3\nusemtl blue\nf 2/2 4/4 3/3\n");
    const Outcome r = runCelray("info " + dir.file("m.obj"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(hasLine(r, "texture coordinates yes")) << r.output;
    EXPECT_TRUE(hasLine(r, "materials           2")) << r.output;
    EXPECT_TRUE(hasLine(r, "  0 red: Kd 1 0 0, texture " + dir.file("red.png"))) << r.output;
    EXPECT_TRUE(hasLine(r, "  1 blue: Kd 0 0 1")) << r.output;
    const nlohmann::json info = infoJson(dir.file("m.obj"));
    EXPECT_EQ(info["textureCoordinates"], true);
    ASSERT_EQ(info["materials"].size(), 2u);
    EXPECT_EQ(info["materials"][1]["name"], "blue");
    EXPECT_EQ(info["materials"][0]["texture"], dir.file("red.png"));

    writeText(dir.file("plain.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Outcome plain = runCelray("info " + dir.file("plain.obj"));
    EXPECT_TRUE(hasLine(plain, "texture coordinates no")) << plain.output;
    EXPECT_TRUE(hasLine(plain, "materials           0 (the scene's material is used)")) << plain.output;
}
