// The material's opacity, traced (tracer/embree/kernel/transparency.hpp): stacked panes give the
// front-to-back over composite of their opaque colours, to float rounding, in either order (and
// the order matters); the image's alpha is what the panes cover; pixels whose rays meet only
// opaque surfaces are those of the all-opaque scene bit for bit; a shadow through panes follows
// the documented rule (the light's transmittance, the product of 1 - opacity, below 1/2 is a
// shadow); the image is byte-identical for 1, 2 and 7 threads.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/support/pane_scenes.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kSize = 96;

// Horizontal panes seen from straight above, the light above them (directional).
Scene panes(const std::vector<Pane>& list, bool alpha) {
    Scene scene = panesFromAbove(list, kSize, alpha);
    scene.image.background = glm::vec3(0.3f, 0.5f, 0.7f);
    return scene;
}

glm::vec4 pixel(const Framebuffer& fb, int x, int y) { return fb.color[fb.index(x, y)]; }

// The over composite, front to back, of each pane's opaque render alone (its colour where it
// covers the pixel), then the background with alpha 0.
std::vector<glm::vec4> expectedComposite(const std::vector<Pane>& list, bool alpha) {
    std::vector<Framebuffer> alone;
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < list.size(); ++i) {
        Pane opaque = list[i];
        opaque.opacity = 1.0f;
        alone.push_back(renderScene(panes({opaque}, true), false, 1));
        order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return list[a].height > list[b].height; });
    const glm::vec3 background = alpha ? glm::vec3(0.0f) : panes({}, alpha).image.background;
    std::vector<glm::vec4> out(std::size_t(kSize) * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::vec3 c(0.0f);
            float through = 1.0f;
            for (std::size_t i : order) {
                const glm::vec4 s = pixel(alone[i], x, y);
                if (s.a == 0.0f) continue;  // the pane does not cover this pixel
                c += through * list[i].opacity * glm::vec3(s);
                through *= 1.0f - list[i].opacity;
            }
            c += through * background;
            out[std::size_t(y) * kSize + x] = glm::vec4(c, 1.0f - through);
        }
    return out;
}

// Returns the number of pixels covered by every pane, after checking every pixel.
int checkComposite(const std::vector<Pane>& list, bool alpha) {
    const Framebuffer fb = renderScene(panes(list, alpha), false, 1);
    const std::vector<glm::vec4> expected = expectedComposite(list, alpha);
    int inside = 0;
    float all = 1.0f;
    for (const Pane& p : list) all *= 1.0f - p.opacity;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec4 want = expected[std::size_t(y) * kSize + x], got = pixel(fb, x, y);
            for (int k = 0; k < (alpha ? 4 : 3); ++k)
                EXPECT_NEAR(got[k], want[k], 2e-6f) << "channel " << k << " at " << x << ", " << y;
            if (std::fabs(want.a - (1.0f - all)) < 1e-6f) ++inside;
        }
    return inside;
}

const Pane kRed{2.0f, glm::vec3(0.9f, 0.1f, 0.1f), 0.5f};
const Pane kGreen{1.0f, glm::vec3(0.1f, 0.8f, 0.2f), 0.25f};
const Pane kBlue{0.0f, glm::vec3(0.1f, 0.2f, 0.9f), 0.6f};

bool sameBytes(const Framebuffer& a, const Framebuffer& b) {
    return a.color.size() == b.color.size() && std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0;
}

}  // namespace

TEST(Transparency, TwoPanesGiveTheOverComposite) {
    for (bool alpha : {false, true}) EXPECT_GT(checkComposite({kRed, kGreen}, alpha), 1000) << "alpha " << alpha;
}

TEST(Transparency, ThreePanesGiveTheOverComposite) {
    for (bool alpha : {false, true}) EXPECT_GT(checkComposite({kRed, kGreen, kBlue}, alpha), 1000) << "alpha " << alpha;
}

TEST(Transparency, TheOrderOfTheLayersMatters) {
    Pane front = kRed, back = kGreen;
    std::swap(front.height, back.height);  // green in front now
    EXPECT_GT(checkComposite({front, back}, true), 1000);
    const Framebuffer redFirst = renderScene(panes({kRed, kGreen}, true), false, 1);
    const Framebuffer greenFirst = renderScene(panes({front, back}, true), false, 1);
    const glm::vec4 a = pixel(redFirst, kSize / 2, kSize / 2), b = pixel(greenFirst, kSize / 2, kSize / 2);
    // Red 0.5 over green 0.25 is mostly red; green 0.25 over red 0.5 is mostly red too but
    // much less so: the red channels differ by 0.5*0.9 - 0.75*0.5*0.9 (times the lit level).
    EXPECT_GT(a.r - b.r, 0.05f);
    EXPECT_GT(b.g - a.g, 0.05f);
    EXPECT_FLOAT_EQ(a.a, b.a);  // the alpha does not depend on the order: 1 - 0.5 * 0.75
    EXPECT_NEAR(a.a, 0.625f, 1e-6f);
}

TEST(Transparency, AFullyOpaqueStackStopsAtTheFirstLayer) {
    Pane opaque = kRed;
    opaque.opacity = 1.0f;
    const Framebuffer one = renderScene(panes({opaque}, true), false, 1);
    const Framebuffer stacked = renderScene(panes({opaque, kGreen}, true), false, 1);
    const glm::vec4 a = pixel(one, kSize / 2, kSize / 2), b = pixel(stacked, kSize / 2, kSize / 2);
    EXPECT_EQ(0, std::memcmp(&a, &b, sizeof a));
    EXPECT_EQ(a.a, 1.0f);
}

TEST(Transparency, PixelsThatSeeOnlyOpaqueSurfacesAreUnchangedBitForBit) {
    // A sphere beside a semi-transparent pane: the scene takes the layered path; every pixel whose
    // first surface is the sphere (or nothing) is the all-opaque scene's.
    Scene scene = panes({Pane{1.0f, glm::vec3(0.2f, 0.9f, 0.3f), 0.4f}}, false);
    scene.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(-1.2f, 0.0f, 0.0f));
    SceneObject sphere;
    sphere.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(1.2f, 0.5f, 0.0f), 0.9f, 64, 32));
    scene.objects.push_back(sphere);
    Scene opaque = scene;
    opaque.objects[0].material.opacity = 1.0f;
    const Framebuffer layered = renderScene(scene, false, 1), plain = renderScene(opaque, false, 1);
    int compared = 0, pane = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            if (plain.records[plain.index(x, y)].object == 0) {
                ++pane;
                continue;
            }
            const glm::vec4 a = pixel(layered, x, y), b = pixel(plain, x, y);
            ASSERT_EQ(0, std::memcmp(&a, &b, sizeof a)) << x << ", " << y;
            ++compared;
        }
    EXPECT_GT(pane, 500);
    EXPECT_GT(compared, 1000);
}

namespace {
// A floor and a pane 1 above it, the light from the side at 45 degrees, so the pane's shadow
// falls beside the pane: the camera sees that floor directly. Returns the floor's shadowed pixels.
int floorShadowPixels(const std::vector<float>& paneOpacities) {
    Scene scene = panes({}, false);
    SceneObject floor;
    floor.mesh = std::make_shared<TriangleMesh>(makeGroundPlane(3.0f, 0.0f, 4));
    scene.objects.push_back(floor);
    for (std::size_t i = 0; i < paneOpacities.size(); ++i) {
        SceneObject pane = paneObject(Pane{1.0f + 0.1f * float(i), glm::vec3(0.5f), paneOpacities[i]}, 0.5f);
        scene.objects.push_back(pane);
    }
    scene.keyLight().setSeedPosition(glm::vec4(-1.0f, 1.0f, 0.0f, 0.0f));
    scene.toon.lighting = LightingMode::Point;
    const Framebuffer fb = renderScene(scene, true, 1);
    int shadowed = 0;
    for (const PixelRecord& r : fb.records)
        if (r.object == 0 && r.shadowed) ++shadowed;
    return shadowed;
}
}  // namespace

TEST(Transparency, AShadowThroughPanesIsCastWhereTheLightsTransmittanceFallsBelowOneHalf) {
    const int opaque = floorShadowPixels({1.0f});
    EXPECT_GT(opaque, 100);
    EXPECT_EQ(floorShadowPixels({0.7f}), opaque);  // transmittance 0.3: shadow
    EXPECT_EQ(floorShadowPixels({0.3f}), 0);       // 0.7: lit
    EXPECT_EQ(floorShadowPixels({0.5f}), 0);       // exactly 1/2: lit
    EXPECT_EQ(floorShadowPixels({0.0f}), 0);
    // Two panes of 0.3: 0.7 * 0.7 = 0.49 < 1/2, a shadow where both stand in the light's way.
    const int both = floorShadowPixels({0.3f, 0.3f});
    EXPECT_GT(both, opaque / 2);
    EXPECT_LE(both, opaque);
    // One opaque pane behind a clear one still shadows.
    EXPECT_GT(floorShadowPixels({0.0f, 1.0f}), opaque / 2);
}

TEST(Transparency, ByteIdenticalForOneTwoAndSevenThreads) {
    Scene scene = panes({kRed, kGreen, kBlue}, true);
    scene.image.samples = 2;
    const Framebuffer one = renderScene(scene, true, 1);
    EXPECT_TRUE(sameBytes(one, renderScene(scene, true, 2)));
    EXPECT_TRUE(sameBytes(one, renderScene(scene, true, 7)));
}

TEST(Transparency, APixelSeeingOnlyPanesOverTheBackgroundHasTheirAlphaInPngAndExr) {
    // Red 0.5 over green 0.25 over nothing: alpha 1 - 0.5 * 0.75 = 0.625 at the centre.
    const Image image = render(panes({kRed, kGreen}, true));
    TempDir dir;
    for (const char* name : {"panes.png", "panes.exr"}) {
        const std::string path = dir.file(name);
        ImageEncoding encoding;
        encoding.alpha = true;  // what image.alpha asks the command line for
        writeImage(image, path, encoding);
        const Image8 read = readImage8(path);
        ASSERT_EQ(read.channels, 4) << name;
        const std::uint8_t alpha = read.at(kSize / 2, kSize / 2)[3];
        EXPECT_NEAR(int(alpha), 159, 1) << name;  // 0.625 * 255 = 159.4
        EXPECT_EQ(int(read.at(0, 0)[3]), 0) << name;  // the background alone
    }
}
