// Defaults that survive flat geometry: under every preset but seed the N.V line and the rim leave a
// flat face seen at a grazing angle alone (a ground plane stays its band colour), keep painting
// curved surfaces, and the raster version does the same; seed keeps its black grazing floor. cel's
// bands tell a lit cube's three visible faces apart.
#include <array>
#include <cmath>
#include <algorithm>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/image/framebuffer.hpp"
#include <celray/compare.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_validation.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 320, kHeight = 200;

// A large ground plane seen from just above it (the far half at a grazing angle) and a sphere
// standing on it: object 0 the plane, object 1 the sphere.
Scene groundAndSphere(const char* preset) {
    Scene scene = sceneWithMesh(makeGroundPlane(40.0f, 0.0f, 8), kWidth, kHeight);
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f, 1.0f, 0.0f), 1.0f, 48, 24));
    scene.objects.push_back(sphere);
    scene.camera.eye = glm::vec3(0.0f, 0.6f, 6.0f);
    scene.camera.target = glm::vec3(0.0f, 0.5f, 0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 50.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 100.0f;
    scene.keyLight().setSeedPosition(glm::vec4(3.0f, 8.0f, 6.0f, 1.0f));
    scene.toon = presetByName(preset);
    scene.lines.enabled = false;  // the shading alone
    validateScene(scene);
    return scene;
}

// How many of the object's pixels differ between two renders of the same view.
int differingPixels(const Framebuffer& a, const Framebuffer& b, std::uint32_t object) {
    int n = 0;
    for (std::size_t i = 0; i < a.records.size(); ++i) {
        if (a.records[i].object != object) continue;
        const int x = int(i % std::size_t(a.width)), y = int(i / std::size_t(a.width));
        n += a.at(x, y) != b.at(x, y);
    }
    return n;
}

int pixelsOf(const Framebuffer& f, std::uint32_t object) {
    int n = 0;
    for (const PixelRecord& r : f.records) n += r.object == object;
    return n;
}

// The cube of side 2 at the origin, flat shaded: four vertices and one normal per face.
TriangleMesh flatCube() {
    TriangleMesh mesh;
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {1.0f, -1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = sign;  // u x v = n: counter-clockwise seen from outside
            const auto base = unsigned(mesh.positions.size());
            for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                mesh.positions.push_back(n + c.x * u + c.y * v);
                mesh.normals.push_back(n);
            }
            mesh.triangles.emplace_back(base, base + 1, base + 2);
            mesh.triangles.emplace_back(base, base + 2, base + 3);
        }
    }
    mesh.source = "flat cube";
    return mesh;
}

}  // namespace

TEST(FlatFaces, TheNVLineAndTheRimLeaveAGrazingGroundPlaneAloneButNotTheSphere) {
    for (const char* preset : {"cel", "point", "soft"}) {
        SCOPED_TRACE(preset);
        const Scene scene = groundAndSphere(preset);
        const Framebuffer shaded = renderScene(scene);
        ASSERT_GT(pixelsOf(shaded, 0), kWidth * kHeight / 4);
        ASSERT_GT(pixelsOf(shaded, 1), 1000);
        // The same view with the N.V line and the rim off: the plane is not one pixel different.
        Scene plain = scene;
        plain.toon.silhouetteLine = false;
        if (plain.toon.model) plain.toon.model->rim.enabled = false;
        const Framebuffer unlined = renderScene(plain);
        EXPECT_EQ(differingPixels(shaded, unlined, 0), 0);
        int black = 0;
        for (std::size_t i = 0; i < shaded.records.size(); ++i) {
            if (shaded.records[i].object != 0) continue;
            EXPECT_FALSE(shaded.records[i].silhouette);
            const glm::vec4 c = shaded.at(int(i % kWidth), int(i / kWidth));
            black += c.r + c.g + c.b < 0.02f;
        }
        EXPECT_EQ(black, 0);
        // The sphere, curved, keeps its N.V line (point, soft) or its rim (cel).
        EXPECT_GT(differingPixels(shaded, unlined, 1), 50);
    }
}

TEST(FlatFaces, SeedStillPaintsTheGrazingPlaneBlack) {
    const Scene scene = groundAndSphere("seed");
    const Framebuffer shaded = renderScene(scene);
    int silhouette = 0;
    for (const PixelRecord& r : shaded.records) silhouette += r.object == 0 && r.silhouette;
    EXPECT_GT(silhouette, kWidth * kHeight / 20);
}

TEST(FlatFaces, TheRasterVersionBoundsTheLineAndTheRimAsTheTracerDoes) {
    for (const char* preset : {"seed", "point", "cel", "soft"}) {
        SCOPED_TRACE(preset);
        const Scene scene = groundAndSphere(preset);
        const CompareResult result = compare(scene);
        const CompareMetrics& m = result.analysis.metrics;
        EXPECT_GE(m.fraction(m.withinOneLevel), 0.999);
        EXPECT_EQ(m.unexplained(), 0u);
        EXPECT_TRUE(result.passed());
    }
}

TEST(FlatFaces, CelTellsALitCubesThreeVisibleFacesApart) {
    Scene scene = sceneWithMesh(flatCube(), 240, 240);
    scene.camera.eye = glm::vec3(4.0f, 3.5f, 5.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 40.0f;
    // A light at infinity whose N.L on the +x, +y and +z faces is 0.2, 0.5 and 0.84: one face in
    // each of cel's bands.
    scene.keyLight().setSeedPosition(glm::vec4(glm::normalize(glm::vec3(0.2f, 0.5f, 0.84f)), 0.0f));
    scene.toon = presetByName("cel");
    scene.lines.enabled = false;
    validateScene(scene);
    const Framebuffer f = renderScene(scene);
    // Each face's most common colour (a face's colour is flat; pixels on its edges may mix).
    std::array<std::map<std::array<float, 3>, int>, 6> colours;
    for (std::size_t i = 0; i < f.records.size(); ++i) {
        const PixelRecord& r = f.records[i];
        if (r.object != 0) continue;
        const glm::vec4 c = f.at(int(i % 240), int(i / 240));
        ++colours[r.primitive / 2][{c.r, c.g, c.b}];
    }
    // Faces 0, 2, 4 are +x, +y, +z: three different colours, far enough apart to read.
    std::vector<std::array<float, 3>> faces;
    for (int face : {0, 2, 4}) {
        const auto& counts = colours[std::size_t(face)];
        ASSERT_FALSE(counts.empty()) << "face " << face << " is not visible";
        auto best = counts.begin();
        for (auto it = counts.begin(); it != counts.end(); ++it)
            if (it->second > best->second) best = it;
        faces.push_back(best->first);
    }
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            float d = 0.0f;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::fabs(faces[std::size_t(a)][std::size_t(k)] - faces[std::size_t(b)][std::size_t(k)]));
            EXPECT_GT(d, 0.05f) << "faces " << 2 * a << " and " << 2 * b;
        }
    const CompareResult result = compare(scene);
    EXPECT_EQ(result.analysis.metrics.unexplained(), 0u);
}
