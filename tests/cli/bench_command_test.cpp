// `celray bench` end to end on a tiny series (a smoke test: its numbers are not checked), and the
// series helpers. Timing targets are measured by the bench itself, never asserted in tests.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "tracer/bench/bench_series.hpp"
#include <celray/error.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/scene_file.hpp>
#include <celray/trace.hpp>

using namespace celray;
using celray::testing::TempDir;

namespace {
std::string readAll(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}
}  // namespace

TEST(BenchSeries, CountsParseWithSuffixes) {
    EXPECT_EQ(bench::parseSeries("10k,100k,1m,10m"), (std::vector<std::size_t>{10000, 100000, 1000000, 10000000}));
    EXPECT_EQ(bench::parseSeries("2500,1.5M,3K"), (std::vector<std::size_t>{2500, 1500000, 3000}));
    for (const char* bad : {"", "1k,", "ten", "1g", "50", "1e12", "-5k", "1k 2k"}) EXPECT_THROW(bench::parseSeries(bad), Error) << bad;
    EXPECT_EQ(bench::countLabel(1000), "1k");
    EXPECT_EQ(bench::countLabel(1500000), "1.5m");
    EXPECT_EQ(bench::countLabel(250), "250");
}

TEST(BenchSeries, MeshesAreBinaryPlySpheresOfAboutTheCount) {
    TempDir dir;
    const bench::SeriesMesh mesh = bench::writeSeriesMesh(dir.path(), 10000);
    EXPECT_NEAR(double(mesh.triangles), 10000.0, 500.0);
    const LoadedMesh loaded = loadMesh(mesh.path);
    EXPECT_EQ(loaded.mesh->triangleCount(), mesh.triangles);
    EXPECT_TRUE(loaded.mesh->stats.normalsFromFile);
    EXPECT_TRUE(loaded.mesh->stats.closed);
}

TEST(BenchCommand, RunsATinySeriesAndWritesTheTableCsvAndPlot) {
    TempDir dir;
    const std::string csv = dir.file("bench.csv"), png = dir.file("bench.png");
    const auto result = celray::testing::runCelray("bench --series 1k,4k --size 96x54 --repeat 1 --setup-repeat 1 --csv " + csv +
                                                   " --plot " + png + " --meshes " + dir.path());
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* row : {"render / limit", "intersect1 / intersect16", "raster frame", "peak RSS", "load + normals + bvh",
                            "start-up: celray --version (ms)", "start-up: to the first traced ray (ms)", "image write: PNG (ms)",
                            "image write: PNG, RGB8 (MB/s)", "image write: EXR, first: module (ms)",
                            "load, mesh files (MB/s)", "load (M triangles/s)", "--aov frame+files / plain"})
        EXPECT_NE(result.output.find(row), std::string::npos) << row << "\n" << result.output;
    const std::string table = readAll(csv);
    std::istringstream lines(table);
    std::string header, first, second, extra;
    std::getline(lines, header);
    std::getline(lines, first);
    std::getline(lines, second);
    EXPECT_FALSE(std::getline(lines, extra)) << table;
    EXPECT_EQ(header.rfind("case,triangles,width,height,threads,load_s", 0), 0u) << header;
    EXPECT_EQ(first.rfind("1k,", 0), 0u) << first;
    EXPECT_EQ(second.rfind("4k,", 0), 0u) << second;
    EXPECT_TRUE(celray::testing::fileExists(png)) << result.output;  // gnuplot-nox is installed by setup.sh
    // What it will do is said before it starts.
    const std::size_t announced = result.output.find("celray: bench: the generated sphere series 1k, 4k triangles at 96x54");
    EXPECT_NE(announced, std::string::npos) << result.output;
    EXPECT_LT(announced, result.output.find("bench 1k:")) << result.output;
    EXPECT_NE(result.output.find("roughly"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("target"), std::string::npos) << "the series shows the project's targets";
    EXPECT_TRUE(celray::testing::fileExists(dir.file("sphere-1k.ply")));  // --meshes keeps them
    // The load throughput's bytes are the mesh file's.
    EXPECT_NE(header.find(",mesh_file_bytes"), std::string::npos) << header;
    EXPECT_EQ(first.substr(first.rfind(',') + 1), std::to_string(std::filesystem::file_size(dir.file("sphere-1k.ply")))) << first;
}

TEST(BenchCommand, ExploreComparesBuildsAndTraversalCalls) {
    TempDir dir;
    const auto result = celray::testing::runCelray("bench --series 2k --size 64x36 --repeat 1 --explore --no-raster --meshes " + dir.path());
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* row : {"low robust", "medium compact", "high", "intersect16", "intersectNM", "intersect1M", "incoherent"})
        EXPECT_NE(result.output.find(row), std::string::npos) << row << "\n" << result.output;
}

TEST(BenchCommand, BadArgumentsAreUsageErrors) {
    // Two lines and exit 2 (tests/cli/usage_errors_test.cpp holds the contract), before any work.
    const auto series = celray::testing::runCelray("bench --series 1q --repeat 1");
    EXPECT_EQ(series.exitCode, 2) << series.output;
    EXPECT_EQ(series.lines().size(), 2u) << series.output;
    EXPECT_EQ(series.output.rfind("celray: --series 1q: ", 0), 0u) << series.output;
    const auto both = celray::testing::runCelray("bench scenes/default.json --series 1k");
    EXPECT_EQ(both.exitCode, 2) << both.output;
    EXPECT_EQ(both.lines(), (std::vector<std::string>{"celray: give either a scene or --series, not both", "try: celray bench --help"}))
        << both.output;
}

namespace {
std::vector<std::string> filesIn(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}
}  // namespace

// Nothing generated where the bench is run: the CSV and the plot are written only where asked, and
// a plot asked for alone leaves no CSV behind (gnuplot's rows go to a scratch folder).
TEST(BenchCommand, WritesTheCsvAndPlotOnlyWhereAsked) {
    TempDir dir;
    const std::string tiny = "bench --series 1k --size 32x18 --repeat 1 --setup-repeat 1 --no-raster --no-startup";
    const auto bare = celray::testing::runShell("cd '" + dir.path() + "' && \"$CELRAY\" " + tiny);
    ASSERT_EQ(bare.exitCode, 0) << bare.output;
    EXPECT_NE(bare.output.find("render / limit"), std::string::npos) << bare.output;
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{}) << bare.output;
    const auto plotOnly = celray::testing::runShell("cd '" + dir.path() + "' && \"$CELRAY\" " + tiny + " --plot p.png");
    ASSERT_EQ(plotOnly.exitCode, 0) << plotOnly.output;
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"p.png"}) << plotOnly.output;  // gnuplot-nox is installed by setup.sh
}

// A user's own scene: no project targets next to it, and gnuplot's warning about a one-point range
// (there is one triangle count) neither shows nor leaves a file behind.
TEST(BenchCommand, AUsersSceneGetsNoTargetsAndAQuietPlot) {
    TempDir dir;
    const std::string csv = dir.file("b.csv"), png = dir.file("b.png");
    const auto result = celray::testing::runCelray("bench " + celray::testing::sourceDir() +
                                                   "/scenes/sphere_point.json --size 64x36 --repeat 1 --setup-repeat 1 --csv " +
                                                   csv + " --plot " + png);
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_EQ(result.output.find("target"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("<="), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("arning"), std::string::npos) << result.output;
    EXPECT_EQ(result.output.find("the generated sphere series"), std::string::npos) << result.output;
    EXPECT_TRUE(celray::testing::fileExists(png)) << result.output;
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file();
    EXPECT_EQ(files, 2u) << "only the CSV and the plot";
}

// The value the table prints on the row that starts with `name`, or "" where there is no such row.
static std::string rowValue(const std::string& output, const std::string& name) {
    const std::size_t at = output.find("\n" + name);
    if (at == std::string::npos) return "";
    std::istringstream line(output.substr(at + 1 + name.size(), output.find('\n', at + 1) - at - 1 - name.size()));
    std::string value;
    line >> value;
    return value;
}

// A scene with textures is timed again with them taken away, at one sample and at 3x3; a scene
// without any prints "-" there.
TEST(BenchCommand, ATexturedSceneIsTimedAgainstItselfUntextured) {
    const auto textured = celray::testing::runCelray("bench " + celray::testing::sourceDir() +
                                                     "/scenes/textured.json --size 96x54 --repeat 1 --setup-repeat 1 --no-raster --no-startup");
    ASSERT_EQ(textured.exitCode, 0) << textured.output;
    for (const char* row : {"textured / untextured, 1 sample", "textured / untextured, 3x3"}) {
        const std::string value = rowValue(textured.output, row);
        ASSERT_FALSE(value.empty() || value == "-") << row << "\n" << textured.output;
        EXPECT_GT(std::stod(value), 0.0) << row;
    }
    const auto plain = celray::testing::runCelray("bench " + celray::testing::sourceDir() +
                                                  "/scenes/sphere_point.json --size 64x36 --repeat 1 --setup-repeat 1 --no-raster --no-startup");
    ASSERT_EQ(plain.exitCode, 0) << plain.output;
    EXPECT_EQ(rowValue(plain.output, "textured / untextured, 1 sample"), "-") << plain.output;
}

TEST(BenchCommand, HelpShowsTheDefaults) {
    const auto result = celray::testing::runCelray("bench --help");
    ASSERT_EQ(result.exitCode, 0) << result.output;
    for (const char* shown : {"]=5", "]=3", "=low", "10k,100k,1m,10m", "CSV output, one row per case (default: none)"})
        EXPECT_NE(result.output.find(shown), std::string::npos) << shown << "\n" << result.output;
    EXPECT_EQ(result.output.find("bench.csv"), std::string::npos) << "no CSV is written unless asked\n" << result.output;
}

// The many-objects case: one mesh file, every object sharing it, traced as instances of one BVH.
TEST(BenchSeries, TheInstanceSceneSharesOneMeshAcrossItsObjects) {
    TempDir dir;
    const std::string path = bench::writeInstanceScene(dir.path(), 40);
    const Scene scene = loadScene(path);
    ASSERT_EQ(scene.objects.size(), 40u);
    for (const SceneObject& object : scene.objects) EXPECT_EQ(object.mesh, scene.objects[0].mesh);
    EXPECT_EQ(scene.objects[0].mesh->triangleCount(), 8960u);
    EXPECT_NE(scene.objects[0].model, scene.objects[39].model);
    EXPECT_EQ(TraceScene(scene).instanceCount(), 40u);  // 39 copies of 8,960 triangles: instanced
}

TEST(BenchCommand, MeasuresManyInstances) {
    const auto result = celray::testing::runCelray("bench --instances 40 --size 64x36 --repeat 1 --setup-repeat 1 --no-raster --csv '' --plot ''");
    ASSERT_EQ(result.exitCode, 0) << result.output;
    EXPECT_NE(result.output.find("40 objects"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("358400"), std::string::npos) << result.output;  // 40 x 8,960 triangles traced
    const auto both = celray::testing::runCelray("bench --instances 40 --series 1k");
    EXPECT_EQ(both.exitCode, 2) << both.output;
}
