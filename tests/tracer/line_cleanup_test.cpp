// Lines that hold on real meshes (issue 23 items 2 and 3): creases follow the shading (a crease
// where the shading normal breaks, unless "creaseOnSmooth"), strokes shorter than "minLength"
// are dropped, and a noisy scan's shading normals can be smoothed without moving its silhouette.
// Under `cel`'s defaults: a flat-shaded cube has every visible edge, a smooth low-poly sphere no
// interior line, and a scan-like noisy blob next to no ink inside its complete outline.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <celray/error.hpp>
#include <celray/scene_file.hpp>
#include <celray/toon_preset.hpp>
#include "tests/tracer/line_scenes.hpp"

using namespace celray;
using namespace celray::testing;

namespace {

// A cube stored flat-shaded, as a file with one normal per face corner has it: 24 vertices.
TriangleMesh flatCube(float half) {
    MeshArrays arrays;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis)
        for (const float side : {-1.0f, 1.0f}) {
            const glm::vec3 n = axes[axis] * side, u = axes[(axis + 1) % 3], v = axes[(axis + 2) % 3] * side;
            const auto base = std::uint32_t(arrays.positions.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                arrays.positions.push_back(half * (n + c.x * u + c.y * v));
                arrays.normals.push_back(n);
            }
            arrays.triangles.push_back({base, base + 1, base + 2});
            arrays.triangles.push_back({base, base + 2, base + 3});
        }
    return *meshFromArrays(arrays, "flat cube").mesh;
}

// An icosphere of `levels` subdivisions (20 * 4^levels triangles, shared midpoints) whose radius
// varies at random by up to `noise` at every vertex: a scan's surface.
MeshArrays noisyBlob(int levels, float noise) {
    MeshArrays arrays;
    const float g = (1.0f + std::sqrt(5.0f)) / 2.0f;
    for (const glm::vec3 p : {glm::vec3(-1, g, 0), glm::vec3(1, g, 0), glm::vec3(-1, -g, 0), glm::vec3(1, -g, 0), glm::vec3(0, -1, g),
                              glm::vec3(0, 1, g), glm::vec3(0, -1, -g), glm::vec3(0, 1, -g), glm::vec3(g, 0, -1), glm::vec3(g, 0, 1),
                              glm::vec3(-g, 0, -1), glm::vec3(-g, 0, 1)})
        arrays.positions.push_back(glm::normalize(p));
    arrays.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},   {4, 9, 5}, {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = midpoints.emplace(key, std::uint32_t(arrays.positions.size()));
            if (inserted) arrays.positions.push_back(glm::normalize(arrays.positions[a] + arrays.positions[b]));
            return it->second;
        };
        std::vector<glm::uvec3> finer;
        for (const glm::uvec3 t : arrays.triangles) {
            const std::uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
            finer.insert(finer.end(), {{t.x, ab, ca}, {t.y, bc, ab}, {t.z, ca, bc}, {ab, bc, ca}});
        }
        arrays.triangles = std::move(finer);
    }
    std::mt19937 random(23);
    std::uniform_real_distribution<float> offset(-noise, noise);
    for (glm::vec3& p : arrays.positions) p *= 1.0f + offset(random);
    return arrays;
}

// `cel`'s look and lines, everything else as lineScene makes it.
Scene celScene(const std::vector<TriangleMesh>& meshes, int width, int height, glm::vec3 eye) {
    Scene scene = lineScene(meshes, width, height, eye, 2.0f);
    scene.toon = presetByName("cel");
    scene.lines = LineStyle{};
    scene.lines.enabled = true;
    return scene;
}

std::size_t pixelIndex(const Framebuffer& fb, int x, int y) { return std::size_t(y) * std::size_t(fb.width) + std::size_t(x); }

// The strongest line within `radius` pixels of image point p.
float strongestNear(const Framebuffer& fb, glm::dvec2 p, int radius) {
    float best = 0.0f;
    for (int y = int(p.y) - radius; y <= int(p.y) + radius; ++y)
        for (int x = int(p.x) - radius; x <= int(p.x) + radius; ++x)
            if (x >= 0 && y >= 0 && x < fb.width && y < fb.height) best = std::max(best, fb.lineStrength[pixelIndex(fb, x, y)]);
    return best;
}

bool onObject(const Framebuffer& fb, int x, int y) { return fb.records[pixelIndex(fb, x, y)].object != kNoHit; }

// Pixels of the object at least `margin` pixels inside its outline (every pixel that near is on it too).
std::vector<std::size_t> interior(const Framebuffer& fb, int margin) {
    std::vector<std::size_t> inside;
    for (int y = margin; y < fb.height - margin; ++y)
        for (int x = margin; x < fb.width - margin; ++x) {
            bool all = true;
            for (int dy = -margin; dy <= margin && all; ++dy)
                for (int dx = -margin; dx <= margin && all; ++dx) all = onObject(fb, x + dx, y + dy);
            if (all) inside.push_back(pixelIndex(fb, x, y));
        }
    return inside;
}

double meanStrengthOverObject(const Framebuffer& fb) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < fb.records.size(); ++k)
        if (fb.records[k].object != kNoHit) sum += fb.lineStrength[k], ++count;
    return count ? sum / double(count) : 1.0;
}

// Of `rays` rays from the image centre, the share whose last object pixel has an outline within 2 px.
double outlineCompleteness(const Framebuffer& fb, int rays) {
    int complete = 0;
    const glm::dvec2 centre(fb.width / 2.0, fb.height / 2.0);
    for (int r = 0; r < rays; ++r) {
        const double angle = 2.0 * 3.14159265358979 * r / rays;
        const glm::dvec2 direction(std::cos(angle), std::sin(angle));
        glm::dvec2 last = centre;
        for (double s = 0.0; s < fb.width; s += 0.25) {
            const glm::dvec2 p = centre + direction * s;
            if (p.x < 0 || p.y < 0 || p.x >= fb.width || p.y >= fb.height) break;
            if (onObject(fb, int(p.x), int(p.y))) last = p;
        }
        complete += strongestNear(fb, last, 2) > 0.5f;
    }
    return double(complete) / rays;
}

// Neighbouring object pixels (both well inside) whose shaded colours differ by a step (a tenth in
// some channel, not a soft gradient): band edges, and the flecks of noise.
std::size_t colourChanges(const Framebuffer& fb) {
    auto step = [&](std::size_t a, std::size_t b) {
        const glm::vec4 d = glm::abs(fb.color[a] - fb.color[b]);
        return std::max(std::max(d.r, d.g), d.b) > 0.1f;
    };
    std::size_t changes = 0;
    for (const std::size_t k : interior(fb, 3)) changes += step(k, k + 1) + step(k, k + std::size_t(fb.width));
    return changes;
}

const glm::vec3 kEye(2.2f, 1.7f, 3.0f);

}  // namespace

TEST(LineCleanup, AFlatShadedCubeUnderCelDrawsEveryVisibleEdge) {
    const float half = 0.7f;
    const Scene scene = celScene({flatCube(half)}, 240, 200, kEye);
    const Framebuffer fb = renderLines(scene);
    ASSERT_FALSE(fb.lineStrength.empty());
    int visible = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (int a = -1; a <= 1; a += 2)
            for (int b = -1; b <= 1; b += 2) {
                // The edge along `axis` at the other two coordinates a, b: visible when either face beside it faces the eye.
                glm::vec3 p0(0.0f), faceA(0.0f), faceB(0.0f);
                p0[(axis + 1) % 3] = a * half, p0[(axis + 2) % 3] = b * half;
                faceA[(axis + 1) % 3] = float(a), faceB[(axis + 2) % 3] = float(b);
                glm::vec3 p1 = p0;
                p0[axis] = -half, p1[axis] = half;
                const bool seen = glm::dot(faceA, kEye - faceA * half) > 0.0f || glm::dot(faceB, kEye - faceB * half) > 0.0f;
                if (!seen) continue;
                ++visible;
                for (int s = 1; s < 20; ++s) {
                    const glm::vec3 p = glm::mix(p0, p1, 0.05f + 0.9f * float(s) / 20.0f);
                    EXPECT_GT(strongestNear(fb, toPixel(scene, p), 1), 0.5f) << "edge along axis " << axis << " at " << a << "," << b << " point " << s;
                }
            }
    EXPECT_EQ(visible, 9);
    EXPECT_GT(countKind(fb, kLineCrease), 100);
}

TEST(LineCleanup, ASmoothLowPolySphereHasNoInteriorLinesUnlessCreaseOnSmooth) {
    Scene scene = celScene({makeSphere(glm::vec3(0.0f), 1.0f, 10, 6)}, 240, 200, kEye);
    const Framebuffer fb = renderLines(scene);
    ASSERT_FALSE(fb.lineStrength.empty());
    float strongest = 0.0f;
    for (const std::size_t k : interior(fb, 3)) strongest = std::max(strongest, fb.lineStrength[k]);
    EXPECT_EQ(strongest, 0.0f) << "a line inside a smooth-shaded sphere";
    EXPECT_GT(outlineCompleteness(fb, 180), 0.99);
    // Today's creases by face angle: the key brings them back.
    scene.lines.creaseOnSmooth = true;
    scene.lines.creaseAngle = 20.0f;
    EXPECT_GT(countKind(renderLines(scene), kLineCrease), 100);
}

TEST(LineCleanup, ANoisyScanUnderCelHasNextToNoInkInsideACompleteOutline) {
    const TriangleMesh blob = *meshFromArrays(noisyBlob(7, 0.004f), "noisy blob").mesh;
    ASSERT_GE(blob.triangleCount(), std::size_t(300000));
    Scene scene = celScene({blob}, 320, 320, glm::vec3(0.0f, 0.0f, 3.2f));
    const Framebuffer fb = renderLines(scene);
    ASSERT_EQ(fb.records.size(), fb.lineStrength.size());
    const double mean = meanStrengthOverObject(fb);
    EXPECT_LE(mean, 0.03);
    EXPECT_GT(outlineCompleteness(fb, 360), 0.99);
    // Creases by face angle alone cover it in "fur": the test above could fail.
    scene.lines.creaseOnSmooth = true;
    const double fur = meanStrengthOverObject(renderLines(scene));
    EXPECT_GT(fur, 0.2);
    std::printf("mean line strength over the blob: %.4f (with creaseOnSmooth: %.4f)\n", mean, fur);
}

TEST(LineCleanup, StrokesShorterThanMinLengthAreDropped) {
    // A dot of a cube on one pixel centre (its outline a diamond under 3 px around) and a cube a
    // few pixels across. 27.47 pixels a unit at the cube's distance; the origin is a pixel corner.
    Scene scene = lineScene({makeCube(0.012f), makeCube(0.08f)}, 200, 120, glm::vec3(0.0f, 0.0f, 6.0f), 1.0f);
    scene.lines.creaseOnSmooth = false;
    const double perUnit = 60.0 / (6.0 * std::tan(20.0 * 3.14159265358979 / 180.0));
    const glm::vec3 dot(float(-26.5 / perUnit), float(-0.5 / perUnit), 0.0f);
    scene.objects[0].model = glm::translate(glm::mat4(1.0f), dot);
    scene.objects[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    auto inkAround = [&](const Framebuffer& fb, glm::vec3 p) { return strongestNear(fb, toPixel(scene, p), 4); };
    scene.lines.minLength = 0.0f;
    const Framebuffer all = renderLines(scene);
    EXPECT_GT(inkAround(all, dot), 0.0f);
    EXPECT_GT(inkAround(all, {1, 0, 0}), 0.0f);
    scene.lines.minLength = 3.0f;
    const Framebuffer kept = renderLines(scene);
    EXPECT_EQ(inkAround(kept, dot), 0.0f) << "the dot's short outline";
    EXPECT_GT(inkAround(kept, {1, 0, 0}), 0.5f) << "the small cube's outline";
}

TEST(LineCleanup, SmoothedNormalsCalmTheBandsAndLeaveTheSilhouette) {
    const MeshArrays arrays = noisyBlob(6, 0.006f);
    const TriangleMesh noisy = *meshFromArrays(arrays, "noisy blob").mesh;
    Scene scene = celScene({makeSphere(glm::vec3(0.0f), 1.0f, 256, 128)}, 240, 240, glm::vec3(0.0f, 0.0f, 3.2f));
    scene.lines.enabled = false;  // the shading alone
    // A smooth sphere's band edges: what the blob's would be without its noise.
    const std::size_t bands = colourChanges(renderLines(scene));
    scene.objects[0].mesh = std::make_shared<TriangleMesh>(noisy);
    const Framebuffer before = renderLines(scene);
    const std::size_t speckled = colourChanges(before);
    EXPECT_GT(speckled, 3 * bands) << "the blob's noise should speckle its bands";
    MeshLoadOptions options;
    options.smoothNormals = 8;
    const TriangleMesh smoothed = *meshFromArrays(arrays, "noisy blob", options).mesh;
    EXPECT_EQ(smoothed.positions, noisy.positions);
    EXPECT_EQ(smoothed.triangles, noisy.triangles);
    scene.objects[0].mesh = std::make_shared<TriangleMesh>(smoothed);
    const Framebuffer after = renderLines(scene);
    ASSERT_EQ(before.records.size(), after.records.size());
    ASSERT_FALSE(before.records.empty());
    for (std::size_t k = 0; k < before.records.size(); ++k)
        ASSERT_EQ(before.records[k].object == kNoHit, after.records[k].object == kNoHit) << "the silhouette moved at pixel " << k;
    const std::size_t calm = colourChanges(after);
    EXPECT_LT(double(calm), 1.25 * double(bands)) << "8 steps of smoothing leave " << calm << " colour steps, the smooth sphere has " << bands;
    std::printf("colour steps inside: smooth sphere %zu, noisy blob %zu, smoothed 8 steps %zu\n", bands, speckled, calm);
}

TEST(LineCleanup, SmoothingKeepsAHardEdgeHard) {
    TriangleMesh cube = flatCube(0.5f);
    const std::vector<glm::vec3> flat = cube.normals;
    MeshArrays arrays;
    arrays.positions = cube.positions, arrays.normals = cube.normals, arrays.triangles = cube.triangles;
    MeshLoadOptions options;
    options.smoothNormals = 20;
    EXPECT_EQ(meshFromArrays(arrays, "flat cube", options).mesh->normals, flat);
    options.smoothNormals = kMaxNormalSmoothingSteps + 1;
    EXPECT_THROW(meshFromArrays(arrays, "flat cube", options), Error);
}

TEST(LineCleanup, ByteIdenticalForAnyThreadCount) {
    MeshLoadOptions options;
    options.smoothNormals = 3;
    const MeshArrays arrays = noisyBlob(5, 0.01f);
    Scene scene = celScene({*meshFromArrays(arrays, "blob", options).mesh, flatCube(0.3f), makeSphere(glm::vec3(0.0f), 0.4f, 10, 6)}, 161, 97,
                           glm::vec3(0.5f, 0.8f, 4.0f));
    scene.objects[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(1.1f, 0.2f, 0.3f));
    scene.objects[2].model = glm::translate(glm::mat4(1.0f), glm::vec3(-1.1f, -0.2f, 0.3f));
    for (const bool onSmooth : {false, true}) {
        scene.lines.creaseOnSmooth = onSmooth;
        const Framebuffer reference = renderLines(scene, 1);
        for (const int threads : {2, 7}) {
            const Framebuffer fb = renderLines(scene, threads, TileOrder::Scrambled);
            EXPECT_EQ(0, std::memcmp(fb.color.data(), reference.color.data(), fb.color.size() * sizeof(glm::vec4))) << threads << " threads";
            EXPECT_EQ(fb.lineStrength, reference.lineStrength) << threads << " threads";
        }
        EXPECT_EQ(meshFromArrays(arrays, "blob", options).mesh->normals, scene.objects[0].mesh->normals);
    }
}

TEST(LineCleanup, TheSceneFileReadsTheKeysAndRefusesBadOnes) {
    const SceneDescription d = parseSceneDescription(
        R"({"lines": {"creaseOnSmooth": true, "minLength": 5}, "objects": [{"mesh": "a.obj", "smoothNormals": 4}, {"mesh": "a.obj"}]})", "s.json");
    EXPECT_TRUE(d.scene.lines.creaseOnSmooth);
    EXPECT_EQ(d.scene.lines.minLength, 5.0f);
    ASSERT_EQ(d.smoothNormals.size(), 2u);
    EXPECT_EQ(d.smoothNormals[0], 4);
    EXPECT_EQ(d.smoothNormals[1], 0);
    for (const char* bad : {R"("smoothNormals": -1)", R"("smoothNormals": 101)", R"("smoothNormals": 2.5)", R"("smoothNormals": "4")"}) {
        try {
            parseSceneDescription(std::string(R"({"objects": [{"mesh": "a.obj", )") + bad + "}]}", "s.json");
            ADD_FAILURE() << bad << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("objects[0].smoothNormals"), std::string::npos) << e.what();
        }
    }
    for (const char* bad : {R"({"lines": {"minLength": -1}})", R"({"lines": {"creaseOnSmooth": 1}})"})
        EXPECT_THROW(parseSceneDescription(bad, "s.json"), Error) << bad;
}
