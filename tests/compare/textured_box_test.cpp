// A box whose six faces each carry a 4x4 checker texture (texture coordinates made in code, the
// texture written by the test through the image writer), seen from a corner: both back ends show
// the checker squares where ray-box intersection in the test says they are, a white texture
// changes no pixel, the traced image does not depend on the thread count, anisotropic filtering
// keeps more of the squares' contrast on a grazing face, and compare explains
// every pixel that differs.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include <celray/compare.hpp>
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/mesh_loader.hpp>
#include <celray/raster.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

constexpr int kWidth = 200, kHeight = 160;
constexpr int kTexels = 64, kSquares = 4;  // 16 texels a square

// Each face: its normal and two axes a, b with a x b = n; a corner n + s a + t b has (u, v) = ((s + 1) / 2, (t + 1) / 2).
struct Face {
    glm::vec3 n, a, b;
};
const Face kFaces[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
};

std::shared_ptr<const TriangleMesh> texturedBox() {
    MeshArrays arrays;
    for (const Face& f : kFaces) {
        const auto base = std::uint32_t(arrays.positions.size());
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            arrays.positions.push_back(f.n + c[0] * f.a + c[1] * f.b);
            arrays.normals.push_back(f.n);
            arrays.texcoords.emplace_back((c[0] + 1) / 2, (c[1] + 1) / 2);
        }
        arrays.triangles.emplace_back(base, base + 1, base + 2);
        arrays.triangles.emplace_back(base, base + 2, base + 3);
    }
    return meshFromArrays(std::move(arrays), "textured box").mesh;
}

// Square (i, j) counted from u = 0 and v = 0 is red when i + j is even, else green.
bool redAt(float u, float v) { return (int(std::floor(u * kSquares)) + int(std::floor(v * kSquares))) % 2 == 0; }

// Written through the image writer, rows top first: row r is at v = 1 - (r + 0.5) / kTexels.
void writeChecker(const std::string& path, bool white = false) {
    Image8 image;
    image.width = image.height = kTexels;
    image.channels = 3;
    for (int r = 0; r < kTexels; ++r)
        for (int c = 0; c < kTexels; ++c) {
            const bool red = redAt((c + 0.5f) / kTexels, 1.0f - (r + 0.5f) / kTexels);
            const std::uint8_t rgb[3] = {std::uint8_t(red ? 230 : 40), std::uint8_t(red ? 40 : 230), 40};
            for (int k = 0; k < 3; ++k) image.pixels.push_back(white ? 255 : rgb[k]);
        }
    writeImage(image, path);
}

Scene boxScene(const std::string& texture) {
    TriangleMesh mesh = *texturedBox();
    Scene scene = sceneWithMesh(mesh, kWidth, kHeight);
    scene.camera.eye = glm::vec3(3.2f, 3.0f, 4.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.keyLight().setSeedPosition(glm::vec4(4.0f, 5.0f, 6.0f, 1.0f));
    Material& m = scene.objects[0].material;
    m.diffuseColor = glm::vec3(1.0f);
    m.ambientColor = glm::vec3(0.0f);
    m.diffuseTexture.path = texture;
    validateScene(scene);
    return scene;
}

// Where the ray through a pixel centre meets the box: face and (u, v), or false (background, or
// within 5 % of a face's edge).
bool analyticHit(const Scene& scene, int x, int y, int& face, glm::vec2& uv) {
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(scene.camera.projection(kWidth, kHeight)) * glm::dmat4(scene.camera.view()));
    const double ndcX = 2.0 * (x + 0.5) / kWidth - 1.0, ndcY = 2.0 * (kHeight - 1 - y + 0.5) / kHeight - 1.0;
    const glm::dvec4 nearPoint = inverse * glm::dvec4(ndcX, ndcY, -1.0, 1.0), farPoint = inverse * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 o = glm::dvec3(nearPoint) / nearPoint.w, d = glm::dvec3(farPoint) / farPoint.w - o;
    double enter = -1e300, leave = 1e300;
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
        const double t0 = (-1.0 - o[k]) / d[k], t1 = (1.0 - o[k]) / d[k];
        if (std::min(t0, t1) > enter) enter = std::min(t0, t1), axis = k;
        leave = std::min(leave, std::max(t0, t1));
    }
    if (enter > leave || enter < 0.0) return false;
    const glm::dvec3 q = o + enter * d;
    const double sign = q[axis] > 0.0 ? 1.0 : -1.0;
    for (face = 0; face < 6; ++face)
        if (double(kFaces[face].n[axis]) == sign) break;
    const double s = glm::dot(q, glm::dvec3(kFaces[face].a)), t = glm::dot(q, glm::dvec3(kFaces[face].b));
    if (std::fabs(s) > 0.95 || std::fabs(t) > 0.95) return false;
    uv = glm::vec2(float((s + 1) / 2), float((t + 1) / 2));
    return true;
}

// Checks every pixel at least a fifth of a square from the squares' borders: red or green as the
// analytic hit says, on the three faces the corner view shows.
void expectCheckerSquares(const Scene& scene, const Image8& image, const char* what) {
    SCOPED_TRACE(what);
    int checked[6] = {}, wrong = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            int face = 0;
            glm::vec2 uv;
            if (!analyticHit(scene, x, y, face, uv)) continue;
            const glm::vec2 inSquare = uv * float(kSquares) - glm::floor(uv * float(kSquares));
            if (std::fabs(inSquare.x - 0.5f) > 0.3f || std::fabs(inSquare.y - 0.5f) > 0.3f) continue;
            const std::uint8_t* p = image.at(x, y);
            const bool red = redAt(uv.x, uv.y);
            // The square's colour leads by far: at least twice the other channel (the face on the
            // light's far side is in the low band, about a fifth of the texel's value).
            const int want = red ? p[0] : p[1], other = red ? p[1] : p[0];
            ++checked[face];
            if (want < 2 * other || want - other < 20) {
                if (++wrong <= 5) ADD_FAILURE() << "pixel " << x << ", " << y << " on face " << face << " at uv " << uv.x << ", " << uv.y
                                                << ": expected " << (red ? "red" : "green") << ", got " << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
            }
        }
    EXPECT_EQ(wrong, 0);
    // The corner view shows faces +x, +y and +z (0, 2 and 4), each with many checked pixels.
    for (int face : {0, 2, 4}) EXPECT_GT(checked[face], 400) << "face " << face;
    for (int face : {1, 3, 5}) EXPECT_EQ(checked[face], 0) << "face " << face;
}

Image8 tracedImage(const Scene& scene, int threads = 0) { return toImage8(renderScene(scene, false, threads).image()); }

}  // namespace

TEST(TexturedBox, BothBackEndsShowTheCheckerSquaresWhereTheyBelong) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    const Scene scene = boxScene(dir.file("checker.png"));
    expectCheckerSquares(scene, tracedImage(scene), "trace");
    expectCheckerSquares(scene, toImage8(renderRaster(scene)), "raster");
}

TEST(TexturedBox, CompareExplainsEveryDifferingPixel) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    const CompareResult result = compare(boxScene(dir.file("checker.png")));
    const CompareMetrics& m = result.analysis.metrics;
    for (int c = 0; c < kPixelClassCount; ++c)
        std::printf("%-20s %zu\n", pixelClassInfo(PixelClass(c)).key, m.classCounts[std::size_t(c)]);
    EXPECT_EQ(m.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
    EXPECT_GT(m.coverageIoU, 0.999);
    // Trilinear filtering by the same rule on both sides: what is left is the two pyramids'
    // filters and llvmpipe's fixed-point weights (measured: 99.76 % of the pixels within one
    // level, 77 of 32000 in the texture class, at this view of about one texel per pixel).
    EXPECT_GE(m.fraction(m.withinOneLevel), 0.99);
    EXPECT_LE(m.fraction(m.count(PixelClass::Texture)), 0.01);
}

TEST(TexturedBox, AWhiteTextureChangesNoPixel) {
    TempDir dir;
    writeChecker(dir.file("white.png"), true);
    const Scene textured = boxScene(dir.file("white.png"));
    Scene plain = textured;
    plain.objects[0].material.diffuseTexture = TextureRef{};
    EXPECT_EQ(tracedImage(textured).pixels, tracedImage(plain).pixels);
    EXPECT_EQ(toImage8(renderRaster(textured)).pixels, toImage8(renderRaster(plain)).pixels);
}

TEST(TexturedBox, TracedImageIndependentOfThreadCount) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    const Scene scene = boxScene(dir.file("checker.png"));
    EXPECT_EQ(tracedImage(scene, 1).pixels, tracedImage(scene, 2).pixels);
}

TEST(TexturedBox, AMissingTextureIsOneLineNamingIt) {
    TempDir dir;
    const Scene scene = boxScene(dir.file("gone.png"));
    for (int side = 0; side < 2; ++side) {
        try {
            if (side == 0) renderScene(scene);
            else renderRaster(scene);
            ADD_FAILURE() << "rendered without its texture";
        } catch (const Error& e) {
            EXPECT_EQ(std::string(e.what()), dir.file("gone.png") + ": cannot read the texture: no such file");
        }
    }
}

TEST(TexturedBox, AnisotropicFilteringChangesOnlyTexturedPixelsAndCompareExplainsThem) {
    TempDir dir;
    writeChecker(dir.file("checker.png"));
    Scene trilinear = boxScene(dir.file("checker.png"));
    // A grazing view of the top face: footprints long across the view, short along it.
    trilinear.camera.eye = glm::vec3(5.0f, 2.0f, 0.8f);
    Scene anisotropic = trilinear;
    anisotropic.objects[0].material.diffuseTexture.filter = TextureFilter::Anisotropic;
    anisotropic.objects[0].material.diffuseTexture.maxAnisotropy = 8;
    const Image8 a = tracedImage(anisotropic, 1), t = tracedImage(trilinear);
    EXPECT_EQ(a.pixels, tracedImage(anisotropic, 2).pixels);  // any thread count
    // The squares' contrast on the grazing face: anisotropic keeps more of it.
    std::size_t changed = 0;
    long contrastA = 0, contrastT = 0;
    for (std::size_t i = 0; i + 2 < a.pixels.size(); i += 3) {
        if (a.pixels[i] != t.pixels[i] || a.pixels[i + 1] != t.pixels[i + 1]) ++changed;
        contrastA += std::abs(int(a.pixels[i]) - int(a.pixels[i + 1]));
        contrastT += std::abs(int(t.pixels[i]) - int(t.pixels[i + 1]));
    }
    EXPECT_GT(changed, 100u);
    EXPECT_GT(contrastA, contrastT);
    const CompareResult result = compare(anisotropic);
    EXPECT_EQ(result.analysis.metrics.unexplained(), 0u);
    EXPECT_TRUE(result.passed());
}
