// Inputs whose cost once grew far beyond what the scene needs, through the command line: each must
// render or be refused with one `celray:` line, within a peak resident set the test measures
// (wait4 of the child). The bounds are generous: the code before each fix went past them by GBs.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/gltf_builder.hpp"
#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

constexpr std::size_t kMiB = std::size_t(1) << 20;

std::string quote(const std::string& s) { return "'" + s + "'"; }

// A grid of 64 x 128 quads (16,384 triangles) placed by `nodes` nodes side by side, as a .gltf.
void writeManyNodes(const std::string& path, int nodes) {
    GltfBuilder b;
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    const int n = 64, m = 128;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i <= n; ++i) p.emplace_back(float(i) / n, float(j) / m, 0.0f);
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const auto a = std::uint32_t(j * (n + 1) + i), c = a + std::uint32_t(n + 1);
            for (const std::uint32_t k : {a, a + 1, c + 1, a, c + 1, c}) idx.push_back(k);
        }
    const int mesh = b.mesh({{"POSITION", b.positions(p)}}, b.indices(idx));
    std::vector<int> roots;
    for (int k = 0; k < nodes; ++k) roots.push_back(b.node({{"mesh", mesh}, {"translation", {(k % 50) * 1.1, (k / 50) * 1.1, 0.0}}}));
    b.scene(roots);
    b.writeGltf(path);
}

std::string sceneWithObject(const std::string& mesh, const std::string& image = "{\"width\": 160, \"height\": 120}") {
    return "{\"image\": " + image + ", \"camera\": {\"eye\": [27, 22, 60], \"target\": [27, 22, 0], \"up\": [0, 1, 0]},\n"
           " \"objects\": [{\"mesh\": \"" + mesh + "\"}]}\n";
}

void expectOneLine(const Outcome& r, const std::string& start, const std::string& fragment) {
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    const std::vector<std::string> lines = r.lines();
    ASSERT_EQ(lines.size(), 1u) << r.output;
    EXPECT_EQ(lines[0].rfind(start, 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(fragment), std::string::npos) << lines[0];
}

}  // namespace

// One 16k-triangle mesh placed by 2000 nodes, as a scene object's mesh: its nodes share the mesh
// (instanced, as a bare glTF's are) instead of 32.8M flattened triangles (4.2 GB peak before).
TEST(MemoryBounds, GltfObjectOfManyNodesIsInstancedNotFlattened) {
    TempDir dir;
    writeManyNodes(dir.file("many.gltf"), 2000);
    writeText(dir.file("scene.json"), sceneWithObject("many.gltf"));
    const std::string render = "exec \"$CELRAY\" render " + quote(dir.file("scene.json")) + " -o " + quote(dir.file("out.png"));

    const Outcome fits = runShell("CELRAY_MEMORY_LIMIT=1G " + render, 120);
    EXPECT_EQ(fits.exitCode, 0) << fits.output;
    EXPECT_TRUE(fileExists(dir.file("out.png")));
    EXPECT_GT(fits.peakRssBytes, 0u);  // measured at all
    EXPECT_LT(fits.peakRssBytes, 400 * kMiB) << fits.peakRssBytes / kMiB << " MiB";

    // Under a limit it does not fit, the estimate refuses it before the build, as for any scene.
    const Outcome refused = runShell("CELRAY_MEMORY_LIMIT=1M " + render, 120);
    expectOneLine(refused, "celray: " + dir.file("scene.json") + ": the scene needs about ", "2000 objects, 16384 triangles in the BVH, 2000 instances");
    EXPECT_LT(refused.peakRssBytes, 400 * kMiB) << refused.peakRssBytes / kMiB << " MiB";
}

// A node matrix whose bottom row is not 0 0 0 1 is refused alike whether the file is rendered as
// a scene or is a scene object's mesh (which flattened it silently before).
TEST(MemoryBounds, NonAffineGltfNodeIsRefusedAsSceneAndAsObjectMesh) {
    TempDir dir;
    GltfBuilder b;
    const int mesh = b.mesh({{"POSITION", b.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}})}}, b.indices({0, 1, 2}));
    b.scene({b.node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}})});
    const std::string gltf = dir.file("projective.gltf");
    b.writeGltf(gltf);
    writeText(dir.file("scene.json"), sceneWithObject("projective.gltf"));
    const std::string expected = "celray: " + gltf + ": node 0: the transform is not affine (its bottom row is 0.5 0 0 1";
    for (const std::string& input : {gltf, dir.file("scene.json")}) {
        SCOPED_TRACE(input);
        const Outcome r = runShell("exec \"$CELRAY\" render " + quote(input) + " -o " + quote(dir.file("out.png")), 60);
        expectOneLine(r, expected, "celray draws affine transforms only");
    }
    EXPECT_FALSE(fileExists(dir.file("out.png")));
}

// Nesting 40,000 objects deep (200 KB) is refused before the parse, which kept key paths whose
// memory grew with the depth's square (2.2-2.9 GB); a scene nested as scenes are still loads.
TEST(MemoryBounds, DeepJsonNestingIsRefusedBeforeTheParse) {
    TempDir dir;
    writeText(dir.file("cube.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    std::string deep = "{\"objects\": [{\"mesh\": \"cube.obj\"}],\n \"extra\": ";
    for (int i = 0; i < 40000; ++i) deep += "{\"a\": ";
    deep += "1";
    for (int i = 0; i < 40000; ++i) deep += "}";
    deep += "}\n";
    writeText(dir.file("deep.json"), deep);
    const Outcome r = runShell("exec \"$CELRAY\" render " + quote(dir.file("deep.json")) + " -o " + quote(dir.file("out.png")), 60);
    expectOneLine(r, "celray: " + dir.file("deep.json") + ": JSON nested 40001 levels deep (line 2), more than the 256", "");
    EXPECT_LT(r.peakRssBytes, 300 * kMiB) << r.peakRssBytes / kMiB << " MiB";

    writeText(dir.file("normal.json"), "{\"objects\": [{\"mesh\": \"cube.obj\", \"materials\": [{\"diffuseColor\": [0.5, 0.5, 0.5]}],\n"
                                       "  \"lines\": {\"color\": [0, 0, 0]}}],\n \"brackets in a string\": \"[[[{{{\"}\n");
    const Outcome normal = runShell("exec \"$CELRAY\" render " + quote(dir.file("normal.json")) + " --size 64x48 -o " + quote(dir.file("out.png")), 60);
    EXPECT_EQ(normal.exitCode, 1) << normal.output;  // the unknown key, named: the parse went through
    EXPECT_NE(normal.output.find("brackets in a string"), std::string::npos) << normal.output;
}

// The estimate counts the render's planes: 3840x2160 with 4x4 samples and a Gaussian filter keeps
// a 2.1 GB supersampled plane (2.7 GB peak), which a 1 GB limit passed when only the framebuffer
// was counted; now refused up front, while the same frame at 640x360 renders under that limit.
// The passes' planes count too: a 1280x720 frame whose estimate fits alone is refused with --aov.
TEST(MemoryBounds, EstimateCountsTheFilterPlaneAndThePasses) {
    TempDir dir;
    writeText(dir.file("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
    writeText(dir.file("scene.json"), "{\"camera\": {\"eye\": [0.5, 0.5, 3], \"target\": [0.5, 0.5, 0], \"up\": [0, 1, 0]},\n"
                                      " \"objects\": [{\"mesh\": \"quad.obj\"}]}\n");
    const std::string render = "CELRAY_MEMORY_LIMIT=1G exec \"$CELRAY\" render " + quote(dir.file("scene.json")) + " --samples 4 --filter gaussian ";
    const Outcome big = runShell(render + "--size 3840x2160 -o " + quote(dir.file("big.png")), 120);
    expectOneLine(big, "celray: " + dir.file("scene.json") + ": the scene needs about ", "3840x2160 image at 4x4 samples");
    EXPECT_NE(big.output.find("more than CELRAY_MEMORY_LIMIT, 1.00 GiB"), std::string::npos) << big.output;
    EXPECT_LT(big.peakRssBytes, 600 * kMiB) << big.peakRssBytes / kMiB << " MiB";
    EXPECT_FALSE(fileExists(dir.file("big.png")));

    const Outcome small = runShell(render + "--size 640x360 -o " + quote(dir.file("small.png")), 120);
    EXPECT_EQ(small.exitCode, 0) << small.output;
    EXPECT_TRUE(fileExists(dir.file("small.png")));

    // 1280x720 at 7x7 samples: 0.9 GB with the filter's planes, 1.4 GB with the passes' ids and planes.
    const std::string passes = "CELRAY_MEMORY_LIMIT=1G exec \"$CELRAY\" render " + quote(dir.file("scene.json")) +
                               " --samples 7 --filter gaussian --size 1280x720 -o " + quote(dir.file("passes.png"));
    const Outcome withPasses = runShell(passes + " --aov " + quote(dir.file("passes.exr")), 120);
    expectOneLine(withPasses, "celray: " + dir.file("scene.json") + ": the scene needs about ", "samples with its passes");
    EXPECT_FALSE(fileExists(dir.file("passes.exr")));
}
