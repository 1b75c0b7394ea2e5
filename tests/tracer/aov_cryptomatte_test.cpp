// The Cryptomatte passes (celray render --aov): the three spheres' layers decode back into each
// object's matte, with fractional edges; wide filters, a lone object and material slots; the
// file holds the ranks the frame needs and no more.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include "tests/tracer/aov_test_scene.hpp"
#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/image_output.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

TEST(AovPasses, CryptomatteDecodesIntoEachObjectsMatteWithFractionalEdges) {
    const AovRender rendered = renderPasses(threeSpheres(4));
    TempDir dir;
    writeChannelImage(rendered.passes, dir.file("crypto.exr"));
    const ChannelImage back = readChannelImage(dir.file("crypto.exr"));
    const CryptomatteDecoder objects(back, "CryptoObject");
    ASSERT_EQ(objects.manifest.size(), 3u);
    const char* names[3] = {"left", "middle", "object2"};
    const auto& alpha = plane(back, "A");
    const auto& objectId = plane(back, "objectId");
    std::vector<float> total(alpha.size(), 0.0f);
    for (int i = 0; i < 3; ++i) {
        const std::vector<float> matte = objects.matte(names[i]);
        const auto [cx, cy] = sphereCentrePixel(i);
        EXPECT_NEAR(matte[std::size_t(cy) * kWidth + std::size_t(cx)], 1.0f, 1e-6f) << names[i];
        int fractional = 0;
        for (std::size_t p = 0; p < matte.size(); ++p) {
            total[p] += matte[p];
            const int x = int(p % kWidth), y = int(p / kWidth);
            const float distance = std::hypot(float(x - cx), float(y - cy));
            if (distance > 25.0f) { EXPECT_EQ(matte[p], 0.0f) << names[i] << " far from its sphere at " << x << "," << y; }
            if (matte[p] > 0.0f && matte[p] < 1.0f) ++fractional;
            // Where the pixel-centre sample sees this object, the object covers part of the pixel at least.
            if (objectId[p] == float(i)) { EXPECT_GT(matte[p], 0.0f); }
        }
        EXPECT_GT(fractional, 20) << names[i] << ": anti-aliased edges";
    }
    // The objects' coverages add up to the pixel's coverage: 1 inside, 0 on the background.
    for (std::size_t p = 0; p < total.size(); ++p) ASSERT_NEAR(total[p], alpha[p], 1e-5f) << p;
    // Each sphere has its own material, so the material mattes are the object mattes.
    const CryptomatteDecoder materials(back, "CryptoMaterial");
    ASSERT_EQ(materials.manifest.size(), 3u);
    EXPECT_EQ(objects.matte("middle"), materials.matte("middle/material0"));
}

// With a wide reconstruction filter each sample weighs for the pixel what it weighs in the colour
// image, so the mattes, the background's share (1 - the colour image's alpha, which the colour
// filter computes on its own) and nothing else make up every pixel, and edges are softer than the
// pixel box's.

TEST(AovPasses, AWideFilterWeighsTheMattesAsTheColourImagesAlpha) {
    Scene scene = threeSpheres(4);
    const AovRender box = renderPasses(scene);
    scene.image.filter = PixelFilter{FilterType::Gaussian, 6.0f};
    const AovRender rendered = renderPasses(scene);
    TempDir dir;
    writeChannelImage(rendered.passes, dir.file("wide.exr"));
    const ChannelImage back = readChannelImage(dir.file("wide.exr"));
    const CryptomatteDecoder objects(back, "CryptoObject"), boxObjects(box.passes, "CryptoObject");
    const auto& alpha = plane(back, "A");
    std::vector<float> total(alpha.size(), 0.0f);
    int soft = 0, boxSoft = 0;
    for (const char* name : {"left", "middle", "object2"}) {
        const std::vector<float> matte = objects.matte(name), boxMatte = boxObjects.matte(name);
        for (std::size_t p = 0; p < matte.size(); ++p) {
            total[p] += matte[p];
            soft += matte[p] > 0.0f && matte[p] < 1.0f;
            boxSoft += boxMatte[p] > 0.0f && boxMatte[p] < 1.0f;
            // The pixel box counts samples: multiples of 1/16, as before filters existed.
            EXPECT_EQ(boxMatte[p] * 16.0f, std::round(boxMatte[p] * 16.0f)) << name << " pixel " << p;
        }
    }
    for (std::size_t p = 0; p < total.size(); ++p) {
        const float colourAlpha = rendered.color.color[p].a;
        // Stored as half: the filtered alpha to half's precision (a box's sample fractions are exact).
        ASSERT_TRUE(withinHalfPrecision(alpha[p], colourAlpha)) << "A is the colour image's filtered alpha, pixel " << p;
        ASSERT_NEAR(total[p] + (1.0f - colourAlpha), 1.0f, 1e-5f) << "objects and background make the pixel, pixel " << p;
    }
    // A Gaussian six pixels wide blurs each edge over several pixels; the box over one.
    EXPECT_GT(soft, 2 * boxSoft) << soft << " soft pixels against the box's " << boxSoft;
}

// One object over a transparent background: its matte is the image's alpha, pixel for pixel, for
// every filter (the Cryptomatte specification's coverage: the filtered weight of the id).

TEST(AovPasses, AOneObjectMatteIsTheImagesAlphaForEveryFilter) {
    Scene scene = threeSpheres(4);
    scene.objects.erase(scene.objects.begin() + 2);
    scene.objects.erase(scene.objects.begin());
    scene.image.alpha = true;
    for (const PixelFilter filter : {PixelFilter{FilterType::Gaussian, 8.0f}, PixelFilter{FilterType::BlackmanHarris, 4.0f},
                                     PixelFilter{FilterType::Box, 1.0f}}) {
        scene.image.filter = filter;
        const AovRender rendered = renderPasses(scene);
        const std::vector<float> matte = CryptomatteDecoder(rendered.passes, "CryptoObject").matte("middle");
        int fractional = 0;
        for (std::size_t p = 0; p < matte.size(); ++p) {
            ASSERT_NEAR(matte[p], rendered.color.color[p].a, 1e-4f) << filterTypeName(filter.type) << " pixel " << p;
            fractional += matte[p] > 0.0f && matte[p] < 1.0f;
        }
        EXPECT_GT(fractional, 50) << filterTypeName(filter.type) << ": the sphere's edge is anti-aliased";
    }
}

// An object with material slots: each sample's material comes from the triangle it hit, so the
// material mattes split the object's matte between its slots (the upper and lower half here).

TEST(AovPasses, MaterialSlotsSplitTheObjectsMatteByTriangle) {
    Scene scene = threeSpheres(4);
    SceneObject& middle = scene.objects[1];
    auto mesh = std::make_shared<TriangleMesh>(*middle.mesh);
    for (const glm::uvec3& t : mesh->triangles)
        mesh->materialSlots.push_back((mesh->positions[t.x] + mesh->positions[t.y] + mesh->positions[t.z]).y > 0.0f ? 1u : 0u);
    mesh->materialNames = {"lower", "upper"};
    middle.mesh = mesh;
    middle.materials = {middle.material, middle.material};
    const AovRender rendered = renderPasses(scene);
    const CryptomatteDecoder objects(rendered.passes, "CryptoObject"), materials(rendered.passes, "CryptoMaterial");
    const std::vector<float> whole = objects.matte("middle"), upper = materials.matte("upper"), lower = materials.matte("lower");
    const auto& materialId = plane(rendered.passes, "materialId");
    const auto [cx, cy] = sphereCentrePixel(1);
    int upperOnly = 0, lowerOnly = 0;
    for (std::size_t p = 0; p < whole.size(); ++p) {
        ASSERT_NEAR(upper[p] + lower[p], whole[p], 1e-6f) << "pixel " << p;
        const int y = int(p / kWidth);
        if (upper[p] == 1.0f) {
            ++upperOnly;
            EXPECT_LT(y, cy + 1) << "the upper half is above the centre (rows count down)";
        }
        if (lower[p] == 1.0f) {
            ++lowerOnly;
            EXPECT_GT(y, cy - 2);
        }
    }
    EXPECT_GT(upperOnly, 100);
    EXPECT_GT(lowerOnly, 100);
    // materialId names the slot of the centre sample's triangle; the two halves differ.
    EXPECT_NE(materialId[std::size_t(cy - 8) * kWidth + std::size_t(cx)], materialId[std::size_t(cy + 8) * kWidth + std::size_t(cx)]);
}

TEST(AovPasses, CryptomatteLayersAreTheRanksTheFrameNeeds) {
    TempDir dir;
    const auto r = runShell("exec \"$CELRAY\" render " + sourceDir() + "/scenes/many_objects.json --size 240x135 --samples 4 -o " +
                            dir.file("c.png") + " --aov " + dir.file("p.exr"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const ChannelImage back = readChannelImage(dir.file("p.exr"));
    for (const char* type : {"CryptoObject", "CryptoMaterial"}) {
        const CryptomatteDecoder decoder(back, type);
        std::set<float> manifestIds;
        for (const auto& entry : decoder.manifest.items()) manifestIds.insert(floatOfHex(entry.value().get<std::string>()));
        int layers = 0;
        while (back.find(std::string(type) + "0" + std::to_string(layers) + ".R")) ++layers;
        ASSERT_GE(layers, 2) << type << ": some pixel ranks three names";
        ASSERT_LE(layers, 3) << type;
        std::size_t mostRanks = 0;
        for (std::size_t p = 0; p < back.planes[0].size(); ++p) {
            std::size_t ranks = 0;
            for (int layer = 0; layer < layers; ++layer) {
                const std::string base = std::string(type) + "0" + std::to_string(layer) + ".";
                for (const auto& [id, coverage] : {std::pair<const char*, const char*>{"R", "G"}, {"B", "A"}}) {
                    const float value = plane(back, base + coverage)[p];
                    if (value == 0.0f) continue;
                    ++ranks;
                    EXPECT_TRUE(manifestIds.count(plane(back, base + id)[p])) << type << " pixel " << p << ": an id of the manifest";
                }
                for (const char* channel : {"R", "G", "B", "A"}) {
                    const auto at = std::find(back.names.begin(), back.names.end(), base + channel);
                    EXPECT_EQ(back.formats[std::size_t(at - back.names.begin())], ChannelFormat::Float) << base << channel;
                }
            }
            mostRanks = std::max(mostRanks, ranks);
        }
        EXPECT_TRUE(mostRanks == std::size_t(2 * layers - 1) || mostRanks == std::size_t(2 * layers)) << type << ": " << layers << " layers for at most " << mostRanks << " ranks";
    }
}
