// The render passes (celray render --aov): a scene of three spheres at known places, rendered with
// its passes, written to a multi-layer EXR and read back. The passes must hold the listed channels,
// agree with the colour image pixel by pixel, name the objects where they are, and carry
// Cryptomatte layers that a decoder written here from the specification turns back into mattes.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/aovs.hpp>
#include <celray/channel_image.hpp>
#include <celray/image_output.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 160, kHeight = 64;
const float kSphereX[3] = {-3.0f, 0.0f, 3.0f};

// Three unit spheres on the x axis, the camera 10 units in front of the middle one. The first two
// are named, the third is left to its fallback name.
Scene threeSpheres(int samples) {
    Scene scene;
    scene.source = "three spheres";
    scene.image.width = kWidth;
    scene.image.height = kHeight;
    scene.image.samples = samples;
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 10.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    scene.camera.fovy = 30.0f;
    scene.keyLight().setSeedPosition(glm::vec4(2.0f, 3.0f, 20.0f, 1.0f));  // seed lighting: towards (2, 3, 10) in view space
    scene.shadows = true;
    const char* names[3] = {"left", "middle", ""};
    const glm::vec3 diffuse[3] = {{0.8f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.2f}, {0.2f, 0.2f, 0.8f}};
    for (int i = 0; i < 3; ++i) {
        SceneObject object;
        object.name = names[i];
        object.mesh = std::make_shared<TriangleMesh>(makeSphere(glm::vec3(kSphereX[i], 0.0f, 0.0f), 1.0f, 96, 48));
        object.material.diffuseColor = diffuse[i];
        scene.objects.push_back(object);
    }
    return scene;
}

AovRender renderPasses(const Scene& scene, int threads = 0) {
    const TraceScene traced(scene);
    RenderOptions options;
    options.threads = threads;
    return renderWithAovs(scene, traced, options);
}

// The pixel the centre of sphere i projects to (the camera looks straight at the middle one).
std::pair<int, int> sphereCentrePixel(int i) {
    const float halfHeight = std::tan(glm::radians(15.0f)) * 10.0f;  // at the spheres' depth
    const float pixelsPerUnit = float(kHeight) / (2.0f * halfHeight);
    return {int(std::floor(kWidth / 2.0f + kSphereX[i] * pixelsPerUnit)), kHeight / 2};
}

const std::vector<float>& plane(const ChannelImage& image, const std::string& name) {
    const std::vector<float>* p = image.find(name);
    if (!p) throw std::runtime_error("no channel " + name);
    return *p;
}

float floatOfHex(const std::string& hex) {
    const std::uint32_t bits = std::uint32_t(std::stoul(hex, nullptr, 16));
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// A Cryptomatte decoder after the specification: find the type's metadata key by its name, read
// its manifest, and sum the coverage of every rank whose id is the name's.
struct CryptomatteDecoder {
    const ChannelImage& image;
    std::string type;
    nlohmann::json manifest;

    CryptomatteDecoder(const ChannelImage& i, const std::string& typeName) : image(i), type(typeName) {
        for (const auto& [key, value] : image.attributes) {
            const std::string prefix = "cryptomatte/", suffix = "/name";
            if (key.rfind(prefix, 0) != 0 || value != type || key.size() <= prefix.size() + suffix.size()) continue;
            const std::string id = key.substr(prefix.size(), key.size() - prefix.size() - suffix.size());
            EXPECT_LE(id.size(), 7u);
            EXPECT_EQ(image.attribute(prefix + id + "/hash"), "MurmurHash3_32");
            EXPECT_EQ(image.attribute(prefix + id + "/conversion"), "uint32_to_float32");
            manifest = nlohmann::json::parse(image.attribute(prefix + id + "/manifest"));
        }
    }
    std::vector<float> matte(const std::string& name) const {
        const float id = floatOfHex(manifest.at(name).get<std::string>());
        std::vector<float> out(std::size_t(image.width) * std::size_t(image.height), 0.0f);
        for (int layer = 0; image.find(type + (layer < 10 ? "0" : "") + std::to_string(layer) + ".R"); ++layer) {
            const std::string base = type + (layer < 10 ? "0" : "") + std::to_string(layer) + ".";
            const auto &r = plane(image, base + "R"), &g = plane(image, base + "G"), &b = plane(image, base + "B"), &a = plane(image, base + "A");
            for (std::size_t p = 0; p < out.size(); ++p) out[p] += (r[p] == id ? g[p] : 0.0f) + (b[p] == id ? a[p] : 0.0f);
        }
        return out;
    }
};

}  // namespace

// The channels the file stores as half: values whose 11 significant bits are enough (unit
// normals, [0, 1] fractions, small integers); the colour, depth and ids stay 32-bit float.
bool storedAsHalf(const std::string& name) {
    for (const char* half : {"A", "N.X", "N.Y", "N.Z", "intensity", "band", "line", "shadow"})
        if (name == half) return true;
    return name.rfind("line.", 0) == 0;
}

// |a - b| within half's rounding of b: half of its last place (2^-11 relative for normal halves,
// 2^-25 absolute below the smallest normal half, 2^-14).
bool withinHalfPrecision(float a, float b) {
    if (a == b) return true;
    return std::abs(double(a) - double(b)) <= std::max(std::abs(double(b)) * std::ldexp(1.0, -11), std::ldexp(1.0, -25));
}

TEST(AovPasses, TheExrHoldsTheListedChannelsAndReadsBackAsRendered) {
    const AovRender rendered = renderPasses(threeSpheres(1));
    TempDir dir;
    writeChannelImage(rendered.passes, dir.file("passes.exr"));
    const ChannelImage back = readChannelImage(dir.file("passes.exr"));
    const std::set<std::string> names(back.names.begin(), back.names.end());
    for (const char* expected : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "intensity", "band", "line", "shadow", "objectId",
                                 "materialId", "CryptoObject00.R", "CryptoObject00.A", "CryptoMaterial00.R", "CryptoMaterial00.A"})
        EXPECT_TRUE(names.count(expected)) << expected;
    // One sample a pixel: no pixel has two names, so one layer of each type (ranks 0 and 1), not three.
    EXPECT_EQ(names.count("CryptoObject01.R") + names.count("CryptoMaterial01.R"), 0u);
    ASSERT_EQ(back.width, kWidth);
    ASSERT_EQ(back.height, kHeight);
    ASSERT_EQ(back.formats.size(), back.names.size());
    int halves = 0;
    for (std::size_t c = 0; c < rendered.passes.names.size(); ++c) {
        const std::string& name = rendered.passes.names[c];
        const auto at = std::find(back.names.begin(), back.names.end(), name);
        ASSERT_NE(at, back.names.end()) << name;
        const std::size_t read = std::size_t(at - back.names.begin());
        const std::vector<float>& got = back.planes[read];
        const std::vector<float>& made = rendered.passes.planes[c];
        ASSERT_EQ(got.size(), made.size()) << name;
        const ChannelFormat expected = storedAsHalf(name) ? ChannelFormat::Half : ChannelFormat::Float;
        EXPECT_EQ(rendered.passes.format(c), expected) << name;
        EXPECT_EQ(back.formats[read], expected) << name << ": the file's type";
        if (expected == ChannelFormat::Float) {
            EXPECT_TRUE(std::memcmp(got.data(), made.data(), got.size() * sizeof(float)) == 0) << name;
            continue;
        }
        ++halves;
        for (std::size_t p = 0; p < got.size(); ++p) ASSERT_TRUE(withinHalfPrecision(got[p], made[p])) << name << " pixel " << p << ": " << got[p] << " for " << made[p];
    }
    EXPECT_EQ(halves, 8) << "A, N.X, N.Y, N.Z, intensity, band, line and shadow";
    // Small integers and the sample fractions of one sample are exact in half.
    for (const char* exact : {"band", "shadow", "A"})
        EXPECT_EQ(plane(back, exact), plane(rendered.passes, exact)) << exact;
    // RGB is the colour image itself.
    const auto& r = plane(back, "R");
    for (std::size_t p = 0; p < r.size(); ++p) ASSERT_EQ(r[p], rendered.color.color[p].r);
}

TEST(AovPasses, BandAndIntensityGiveTheColourOfEveryCoveredPixel) {
    const Scene scene = threeSpheres(1);
    const AovRender rendered = renderPasses(scene);
    const ChannelImage& passes = rendered.passes;
    const auto &band = plane(passes, "band"), &intensity = plane(passes, "intensity"), &object = plane(passes, "objectId"),
               &alpha = plane(passes, "A");
    const ToonPreset& toon = scene.toon;
    int checked = 0, perBand[3] = {0, 0, 0};
    for (std::size_t p = 0; p < band.size(); ++p) {
        if (alpha[p] != 1.0f) continue;
        const Material& m = scene.objects[std::size_t(object[p])].material;
        const glm::vec3 shown(rendered.color.color[p]);
        if (shown == glm::vec3(0.0f)) continue;  // the silhouette line: black in any band
        // The seed's colour of each band at this intensity (toon_shading.cpp's order of operations).
        const float i = intensity[p];
        const glm::vec3 base = m.ambientColor + m.diffuseColor * i;
        const glm::vec3 byBand[3] = {base * toon.lowScale, base * toon.midScale, base * m.shininess * toon.lowScale};
        const int b = int(band[p]);
        ASSERT_GE(b, 0);
        ASSERT_LE(b, 2);
        const glm::vec3 expected = glm::clamp(byBand[b], 0.0f, 1.0f);
        ASSERT_LT(glm::length(shown - expected), 1e-6f) << "pixel " << p << " band " << b << " intensity " << i;
        for (int other = 0; other < 3; ++other)
            if (other != b && glm::length(glm::clamp(byBand[other], 0.0f, 1.0f) - expected) > 1e-3f) { EXPECT_GT(glm::length(shown - glm::clamp(byBand[other], 0.0f, 1.0f)), 1e-4f); }
        ++perBand[b];
        ++checked;
    }
    EXPECT_GT(checked, 1000);
    for (int b = 0; b < 3; ++b) EXPECT_GT(perBand[b], 20) << "band " << b << " should appear on these spheres";
}

TEST(AovPasses, IdsDepthAndNormalMatchTheSceneWhereEachObjectIsSeen) {
    const AovRender rendered = renderPasses(threeSpheres(1));
    const ChannelImage& passes = rendered.passes;
    const auto &object = plane(passes, "objectId"), &material = plane(passes, "materialId"), &depth = plane(passes, "Z"),
               &nz = plane(passes, "N.Z"), &alpha = plane(passes, "A");
    for (int i = 0; i < 3; ++i) {
        const auto [x, y] = sphereCentrePixel(i);
        const std::size_t p = std::size_t(y) * kWidth + std::size_t(x);
        EXPECT_EQ(object[p], float(i)) << "sphere " << i;
        EXPECT_EQ(material[p], float(i)) << "each sphere has a material of its own";
        // The ray towards a sphere's centre meets it |C| - 1 from the eye, at view depth
        // (|C| - 1) * 10 / |C| (C the centre relative to the eye); the tessellation lies within 0.02.
        const float distance = std::hypot(kSphereX[i], 10.0f);
        EXPECT_NEAR(depth[p], (distance - 1.0f) * 10.0f / distance, 0.03f) << "sphere " << i;
        EXPECT_GT(nz[p], 0.9f) << "the normal faces the camera";
        EXPECT_EQ(alpha[p], 1.0f);
    }
    // Between the spheres and in the corners: background.
    for (const std::size_t p : {std::size_t(0), std::size_t(kWidth - 1), std::size_t(kHeight - 1) * kWidth}) {
        EXPECT_EQ(object[p], -1.0f);
        EXPECT_EQ(material[p], -1.0f);
        EXPECT_TRUE(std::isinf(depth[p]) && depth[p] > 0.0f);
        EXPECT_EQ(alpha[p], 0.0f);
    }
}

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

TEST(AovPasses, TheSceneFilePicksThePasses) {
    Scene scene = threeSpheres(1);
    scene.image.aovs = {"Z", "CryptoObject"};
    const AovRender rendered = renderPasses(scene);
    // One sample: one Cryptomatte layer (the frame has no pixel of two names).
    std::vector<std::string> expected = {"R", "G", "B", "A", "Z"};
    for (const char* c : {".R", ".G", ".B", ".A"}) expected.push_back(std::string("CryptoObject00") + c);
    EXPECT_EQ(rendered.passes.names, expected);
}

TEST(AovPasses, LinePassesHoldTheStrengthPerKind) {
    Scene scene = threeSpheres(1);
    scene.lines.enabled = true;
    scene.lines.width = 3.0f;
    const AovRender rendered = renderPasses(scene);
    const auto &line = plane(rendered.passes, "line"), &outline = plane(rendered.passes, "line.outline");
    ASSERT_NE(rendered.passes.find("line.crease"), nullptr);
    int onOutline = 0;
    for (std::size_t p = 0; p < line.size(); ++p) {
        EXPECT_LE(outline[p], line[p]);
        onOutline += outline[p] > 0.5f;
    }
    EXPECT_GT(onOutline, 100) << "the three silhouettes are outlined";
}

TEST(AovPasses, CommandLineFilesAreByteIdenticalForOneTwoAndSevenThreads) {
    TempDir dir;
    // The pixel box, and a wide filter (whose Cryptomatte ranking reads other rows' samples).
    for (const char* filter : {"box", "gaussian:5"}) {
        std::string reference;
        for (const int threads : {1, 2, 7}) {
            const std::string passes = dir.file("p" + std::to_string(threads) + ".exr");
            const auto r = runShell("exec \"$CELRAY\" render " + sourceDir() + "/scenes/many_objects.json --size 150x97 --samples 2 --shadows --filter " +
                                    filter + " --threads " + std::to_string(threads) + " -o " + dir.file("c.png") + " --aov " + passes);
            ASSERT_EQ(r.exitCode, 0) << r.output;
            std::ifstream in(passes, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            ASSERT_GT(bytes.size(), 1000u);
            if (reference.empty()) reference = bytes;
            EXPECT_TRUE(bytes == reference) << filter << ", " << threads << " threads";
        }
    }
}

// Cryptomatte writes the layers the frame's ranks fill and no more: over 26 objects at 4x4 samples
// (pixels where the ground and two or more objects meet), the most ranks any pixel fills is one of
// the two the last layer holds, and every id written is in the manifest.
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

TEST(AovPasses, BadRequestsFailWithOneLine) {
    TempDir dir;
    const std::string scene = sourceDir() + "/scenes/default.json";
    auto r = runShell("exec \"$CELRAY\" render " + scene + " --size 32x32 -o " + dir.file("c.png") + " --aov " + dir.file("p.png"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("name it .exr"), std::string::npos) << r.output;
    r = runShell("exec \"$CELRAY\" render " + scene + " --size 32x32 -o " + dir.file("c.exr") + " --aov " + dir.file("c.exr"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("file of their own"), std::string::npos) << r.output;
    writeText(dir.file("bad.json"), R"({"image": {"aovs": ["Z", "depth"]}, "objects": [{"mesh": ")" + sourceDir() +
                                         R"(/scenes/meshes/cube.ply"}]})");
    r = runShell("exec \"$CELRAY\" render " + dir.file("bad.json") + " -o " + dir.file("c.png") + " --aov " + dir.file("p.exr"));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.output.find("image.aovs[1]: unknown pass \"depth\""), std::string::npos) << r.output;
}
