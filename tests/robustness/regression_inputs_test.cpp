// Inputs the fuzzers found crashing (or hanging) celray, kept and replayed through the same path
// the fuzz targets take. Each must now load and render, or be refused with celray::Error naming
// the file in one line; the expected refusal is checked where the fix made one.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/error.hpp>
#include <celray/framing.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace fs = std::filesystem;

namespace {

// File name -> what its refusal must say ("" where loading and rendering it is also fine).
const std::map<std::string, std::string> kExpected = {
    {"corner_without_vertex.obj", "face corner '/6"},  // aborted on OpenMesh's assertion
    {"overflowing_normal.off", ""},                    // gave NaN vertex normals
    // aborted on Embree's ray assertion; celray's OBJ reader refuses its corrupt face corner first,
    // so the same huge vertex without the corruption keeps the range check covered
    {"beyond_trace_range.obj", "line 15: face corner '6??4': '6??4' is not an index"},
    {"beyond_trace_range_clean.obj", "celray traces geometry within"},
    {"number_overflow.json", "malformed JSON: number overflow"},   // escaped as a bare nlohmann exception
    {"ply_header_without_end.ply", "has no end_header line"},      // OpenMesh's header loop never ended
    {"off_count_overflow.off", "is out of range for a count"},     // read for minutes, then ran out of memory
    // Issue 15: float area and distance tests refused ("no triangle with non-zero area", "light:
    // position is at the camera eye" for the light the framing placed) or dropped valid geometry.
    {"tetrahedron_1e10.off", ""},
    {"tetrahedron_1e-7.off", ""},
    {"ground_triangle_1e10.obj", ""},
    // Issue 15: valid files misread (OpenMesh skipped a vertex list property as one value) or
    // refused for the wrong reason, and NaN accepted in ASCII STL only.
    {"ply_vertex_list_ascii.ply", ""},
    {"ply_vertex_list_binary_le.ply", ""},
    {"ply_vertex_list_binary_be.ply", ""},
    {"off_binary_big_endian.off", "binary OFF in big-endian byte order"},
    {"off_face_colour.off", "face 0: 3 more numbers follow its 3 vertex indices on the same line (a face colour?)"},
    {"off_counts_on_header_line.off", "the OFF reader takes the vertex, face and edge counts from the next line"},
    {"stl_ascii_vertex_nan.stl", "vertex 0 has a non-finite coordinate"},
    // behind a byte-order mark, a first line that is not OFF reached OpenMesh's binary OFF reader,
    // which allocated 2 GB for a face's corners (mesh fuzzer)
    {"off_bom_without_header.off", "is not an OFF header"},
    // the vertex-list rewrite recursed until the stack overflowed (mesh fuzzer)
    {"ply_two_vertex_elements.ply", "has a vertex element whose list properties cannot be separated"},
    // Issue 15: the tracer ignored a projective bottom row that the raster divides by (exit 0, IoU 0.23 and 0).
    {"non_affine_bottom_row_ones.json", "objects[0].matrix: the bottom row (elements 3, 7, 11, 15) is 1 1 1 1"},
    {"non_affine_w_minus_one.json", "objects[0].matrix: the bottom row (elements 3, 7, 11, 15) is 0 0 0 -1"},
};

// Inputs that are valid: they must load and render (a refusal of any kind fails).
const std::set<std::string> kMustRender = {"tetrahedron_1e10.off", "tetrahedron_1e-7.off", "ground_triangle_1e10.obj",
                                           "ply_vertex_list_ascii.ply", "ply_vertex_list_binary_le.ply", "ply_vertex_list_binary_be.ply"};

std::vector<std::string> filesIn(const std::string& folder) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder)) files.push_back(entry.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

void expectOneLineNamingTheFile(const std::string& path, const std::string& message) {
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    const auto expected = kExpected.find(fs::path(path).filename().string());
    ASSERT_NE(expected, kExpected.end()) << "add " << path << " to kExpected";
    EXPECT_NE(message.find(expected->second), std::string::npos) << message;
}

void renderTiny(const LoadedMesh& loaded) {
    Scene scene;
    scene.source = loaded.mesh->source;
    scene.image.width = 6;
    scene.image.height = 4;
    SceneObject object;
    object.mesh = loaded.mesh;
    scene.objects.push_back(object);
    frameScene(scene);
    placeLightBehindEye(scene);
    scene.shadows = true;
    validateScene(scene);
    for (const glm::vec4& c : render(scene).color) ASSERT_TRUE(std::isfinite(c.r + c.g + c.b));
}

}  // namespace

TEST(RegressionInputs, MeshesFoundByTheFuzzerLoadOrAreRefused) {
    const auto files = filesIn(sourceDir() + "/tests/robustness/inputs/mesh");
    ASSERT_GE(files.size(), 4u);
    for (const std::string& path : files) {
        SCOPED_TRACE(path);
        try {
            const LoadedMesh loaded = loadMesh(path);
            for (const glm::vec3& n : loaded.mesh->normals) ASSERT_TRUE(std::isfinite(n.x + n.y + n.z));
            renderTiny(loaded);
            const auto expected = kExpected.find(fs::path(path).filename().string());
            ASSERT_NE(expected, kExpected.end());
            EXPECT_EQ(expected->second, "") << "expected a refusal";
            // A file the vertex list once shifted: its four vertices and two faces, read as written.
            if (fs::path(path).filename().string().rfind("ply_vertex_list", 0) == 0) {
                const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
                EXPECT_EQ(loaded.mesh->positions, corners);
                ASSERT_EQ(loaded.mesh->triangleCount(), 2u);
                EXPECT_EQ(loaded.mesh->triangles[1], glm::uvec3(1, 3, 2));
            }
        } catch (const Error& e) {
            EXPECT_EQ(kMustRender.count(fs::path(path).filename().string()), 0u) << "a valid input was refused: " << e.what();
            expectOneLineNamingTheFile(path, e.what());
        }
    }
}

TEST(RegressionInputs, ScenesFoundByTheFuzzerParseOrAreRefused) {
    const auto files = filesIn(sourceDir() + "/tests/robustness/inputs/scene");
    ASSERT_GE(files.size(), 1u);
    for (const std::string& path : files) {
        SCOPED_TRACE(path);
        try {
            loadSceneFile(path);
            ADD_FAILURE() << "expected a refusal";
        } catch (const Error& e) {
            expectOneLineNamingTheFile(path, e.what());
        }
    }
}
