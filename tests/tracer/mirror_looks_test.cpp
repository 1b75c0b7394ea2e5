// A mirror's bounce hits are shaded by the primary hits' own shading (shade_hits.hpp): a textured
// object and an object with a toon block of its own, seen in a flat full mirror, show the colours
// that the same objects mirrored below a mirror-less world show seen directly (the texture with its
// footprint carried through the mirror, the object's own bands and rim), pixel for pixel, and the
// same bytes for any thread count.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/toon_preset.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

// A unit cube, each face's texture coordinates across the whole face.
std::shared_ptr<const TriangleMesh> texturedCube() {
    const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                   {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                   {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    MeshArrays arrays;
    for (const auto& f : faces) {
        const auto base = std::uint32_t(arrays.positions.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            arrays.positions.push_back(f[0] + c[0] * f[1] + c[1] * f[2]);
            arrays.normals.push_back(f[0]);
            arrays.texcoords.emplace_back((c[0] + 1) / 2, (c[1] + 1) / 2);
        }
        arrays.triangles.emplace_back(base, base + 1, base + 2);
        arrays.triangles.emplace_back(base, base + 2, base + 3);
    }
    return meshFromArrays(std::move(arrays), "textured cube").mesh;
}

// 8x8 squares of 8 texels, orange and teal: fine enough that a wrong footprint shows.
void writeChecker(const std::string& path) {
    Image8 image;
    image.width = image.height = 64;
    image.channels = 3;
    for (int r = 0; r < 64; ++r)
        for (int c = 0; c < 64; ++c) {
            const bool odd = ((r / 8) + (c / 8)) % 2 != 0;
            const std::uint8_t rgb[3] = {std::uint8_t(odd ? 240 : 30), std::uint8_t(odd ? 140 : 180), std::uint8_t(odd ? 30 : 170)};
            for (std::uint8_t v : rgb) image.pixels.push_back(v);
        }
    writeImage(image, path);
}

// A floor at y = 0 (a full mirror, or none), a textured cube and a sphere with its own toon
// model above it, or (mirroredBelow) both mirrored below y = 0 with no floor. The light runs
// along +x and z, its own mirror image in the floor.
Scene mirrorScene(const std::string& texture, bool mirroredBelow) {
    Scene scene = sceneWithMesh(makeGroundPlane(8.0f, 0.0f, 4), 200, 160);
    scene.objects[0].material.diffuseColor = glm::vec3(0.3f, 0.3f, 0.35f);
    scene.objects[0].material.mirror = 1.0f;
    const glm::mat4 flip = mirroredBelow ? glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, -1.0f, 1.0f)) : glm::mat4(1.0f);
    SceneObject cube;
    cube.mesh = texturedCube();
    cube.model = flip * glm::translate(glm::mat4(1.0f), glm::vec3(-1.4f, 1.3f, 0.0f)) *
                 glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(0.0f, 1.0f, 0.0f));
    cube.material.diffuseColor = glm::vec3(1.0f);
    cube.material.ambientColor = glm::vec3(0.1f);
    cube.material.diffuseTexture.path = texture;
    scene.objects.push_back(cube);
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(0.0f), 1.0f, 64, 32));
    sphere.model = flip * glm::translate(glm::mat4(1.0f), glm::vec3(1.4f, 1.3f, 0.0f));
    sphere.material.diffuseColor = glm::vec3(0.9f, 0.5f, 0.2f);
    sphere.material.ambientColor = glm::vec3(0.2f, 0.1f, 0.05f);
    scene.objects.push_back(sphere);
    if (mirroredBelow) scene.objects.erase(scene.objects.begin());
    scene.toon = presetByName("cel");
    // The sphere's own look: three flat colours and a rim, nothing like the scene's bands.
    ToonModel own = *scene.toon.model;
    own.bands.clear();
    own.bands.push_back(ToonModelBand{0.0f, true, glm::vec3(0.1f, 0.1f, 0.5f), 1.0f});
    own.bands.push_back(ToonModelBand{0.3f, true, glm::vec3(0.2f, 0.7f, 0.3f), 1.0f});
    own.bands.push_back(ToonModelBand{0.7f, true, glm::vec3(1.0f, 0.9f, 0.6f), 1.0f});
    own.rim.enabled = true;
    own.rim.threshold = 0.35f;
    own.rim.litSideOnly = false;
    own.rim.color = glm::vec3(1.0f, 0.2f, 0.8f);
    scene.objects.back().toon = own;
    scene.camera.eye = glm::vec3(0.0f, 3.5f, 8.0f);
    scene.camera.target = glm::vec3(0.0f, 0.0f, 0.0f);
    scene.camera.up = glm::vec3(0, 1, 0);
    scene.camera.fovy = 45.0f;
    scene.camera.near = 0.5f;
    scene.camera.far = 40.0f;
    scene.keyLight().setSeedPosition(glm::vec4(1.0f, 0.0f, 0.4f, 0.0f));
    scene.toon.lighting = LightingMode::Point;
    scene.toon.silhouetteLine = false;
    return scene;
}

}  // namespace

TEST(MirrorLooks, ATexturedObjectAndAnObjectsOwnLookShowInAMirrorAsSeenDirectly) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    const Framebuffer mirrored = renderScene(mirrorScene(dir.file("checker.png"), false), false, 1);
    const Framebuffer reference = renderScene(mirrorScene(dir.file("checker.png"), true), false, 1);
    // Per object of the reference: pixels where the mirror shows it, and of those the ones whose
    // colour matches (the mirror's share is 1 and its tint white: its arithmetic adds nothing; the
    // bounce rays start on the mirrored camera rays' lines, so what is left is their rounding).
    int compared[2] = {0, 0}, equal[2] = {0, 0}, differentColours = 0;
    glm::vec3 firstColour(-1.0f);
    for (int y = 0; y < mirrored.height; ++y)
        for (int x = 0; x < mirrored.width; ++x) {
            const PixelRecord& m = mirrored.records[mirrored.index(x, y)];
            const PixelRecord& r = reference.records[reference.index(x, y)];
            if (m.object != 0 || r.object > 1) continue;  // the floor here, a mirrored object there
            const glm::vec3 a(mirrored.color[mirrored.index(x, y)]), b(reference.color[reference.index(x, y)]);
            ++compared[r.object];
            equal[r.object] += glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(2e-3f)));
            if (r.object == 0) {
                if (firstColour.x < 0.0f) firstColour = b;
                differentColours += glm::any(glm::greaterThan(glm::abs(b - firstColour), glm::vec3(0.1f)));
            }
        }
    EXPECT_GT(compared[0], 1500);
    EXPECT_GT(compared[1], 1000);
    EXPECT_GT(differentColours, 300);  // the checker shows in the reference: a test of the texture
    EXPECT_GT(equal[0], compared[0] * 97 / 100) << "textured cube: " << equal[0] << " of " << compared[0];
    EXPECT_GT(equal[1], compared[1] * 97 / 100) << "own look: " << equal[1] << " of " << compared[1];
}

TEST(MirrorLooks, TexturesAndLooksInAMirrorAreTheSameBytesForOneTwoAndSevenThreads) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    Scene scene = mirrorScene(dir.file("checker.png"), false);
    scene.objects[0].material.mirror = 0.7f;
    scene.image.samples = 2;  // sub-pixel samples: each its own footprint through the mirror
    const Framebuffer one = renderScene(scene, true, 1);
    for (int threads : {2, 7}) {
        const Framebuffer other = renderScene(scene, true, threads);
        ASSERT_EQ(one.color.size(), other.color.size());
        EXPECT_EQ(std::memcmp(one.color.data(), other.color.data(), one.color.size() * sizeof(glm::vec4)), 0) << threads;
    }
}
