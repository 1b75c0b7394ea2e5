// The raster version through OpenGL (Mesa llvmpipe here): the seed's program against the shading
// function, the preset variant against the seed's file, MSAA, and every way GL can refuse.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "tests/support/test_support.hpp"
#include "toon/raster/raster_renderer.hpp"
#include "toon/base/atomic_file.hpp"
#include "toon/base/input_file.hpp"
#include "toon/raster/shader_sources.hpp"
#include "toon/shading/toon_shading.hpp"
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/procedural_meshes.hpp>
#include <celray/scene_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

Scene sphereScene(int width = 160, int height = 120) {
    Scene scene = sceneWithMesh(makeSphere(glm::vec3(0.0f), 1.0f, 64, 32), width, height);
    scene.camera.eye = glm::vec3(0.0f, 0.0f, 4.0f);
    scene.camera.target = glm::vec3(0.0f);
    scene.keyLight().setSeedPosition(glm::vec4(2.0f, 3.0f, 9.0f, 1.0f));  // in view space (2, 3, 5): N.L = 0.81 at the centre
    scene.image.background = glm::vec3(0.2f, 0.4f, 0.6f);
    return scene;
}

Scene loadAtSize(const std::string& path, int width, int height) {
    SceneLoadOptions options;
    options.width = width;
    options.height = height;
    return loadSceneFile(path, options).scene;
}

int maxChannelDiff(const Image8& a, const Image8& b, std::size_t pixel) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[pixel * 3 + c]) - int(b.pixels[pixel * 3 + c])));
    return d;
}

}  // namespace

TEST(Raster, BackgroundIsTheClearColourAndTheImageIsTopRowFirst) {
    // Only the top half of the picture holds the sphere: moving it up must show in the first rows.
    Scene scene = sphereScene();
    scene.objects[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.9f, 0.0f)) * glm::scale(glm::mat4(1.0f), glm::vec3(0.4f));
    raster::RasterRenderer renderer(scene);
    const Image8 image = renderer.render().image;
    ASSERT_EQ(image.width, 160);
    ASSERT_EQ(image.height, 120);
    ASSERT_EQ(image.channels, 3);
    const std::uint8_t* corner = image.at(0, image.height - 1);
    EXPECT_EQ(corner[0], quantizeUnorm8(0.2f));
    EXPECT_EQ(corner[1], quantizeUnorm8(0.4f));
    EXPECT_EQ(corner[2], quantizeUnorm8(0.6f));
    auto isBackground = [&](int x, int y) {
        const std::uint8_t* p = image.at(x, y);
        return p[0] == corner[0] && p[1] == corner[1] && p[2] == corner[2];
    };
    int topCovered = 0, bottomCovered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) (y < image.height / 2 ? topCovered : bottomCovered) += !isBackground(x, y);
    EXPECT_GT(topCovered, 500);
    EXPECT_EQ(bottomCovered, 0);
}

TEST(Raster, CentrePixelIsTheSeedShadingOfThatPoint) {
    // At the image centre the eye ray meets the unit sphere at (0, 0, 1) with normal (0, 0, 1):
    // the seed's fragment shader there, evaluated by the shading function, is the expected colour.
    const Scene scene = sphereScene(161, 121);
    raster::RasterRenderer renderer(scene);
    const Image8 image = renderer.render().image;
    HitRecord hit;
    const glm::mat4 view = scene.camera.view();
    hit.normalView = glm::mat3(view) * glm::vec3(0, 0, 1);
    hit.positionView = glm::vec3(view * glm::vec4(0, 0, 1, 1));
    hit.lightView = view * scene.keyLight().seedPosition();
    const ToonSample expected = shadeToon(hit, scene.objects[0].material, scene.toon);
    const std::uint8_t* centre = image.at(80, 60);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(int(centre[c]), int(quantizeUnorm8(expected.color[c])), 1) << "channel " << c;
    EXPECT_EQ(expected.band, ToonBand::Mid);
}

TEST(Raster, PresetVariantWithTheSeedNumbersWritesTheSeedShadersPixels) {
    // toon.frag (no variant) is what any non-seed preset runs; with the seed's numbers as uniforms it must
    // be the seed's phong.frag pixel for pixel, which is what makes its other outputs trustworthy.
    TempDir folder;
    std::filesystem::copy_file(sourceDir() + "/toon/raster/shaders/phong.vert", folder.file("phong.vert"));
    std::filesystem::copy_file(sourceDir() + "/toon/raster/shaders/toon.frag", folder.file("phong.frag"));
    const Scene scene = loadAtSize(sourceDir() + "/scenes/default.json", 320, 180);
    raster::RasterRenderer seed(scene);
    EXPECT_NE(seed.setup().colorProgram.find("built-in phong.frag"), std::string::npos);
    RasterOptions variantOptions;
    variantOptions.shaderFolder = folder.path();
    raster::RasterRenderer variant(scene, variantOptions);
    const Image8 a = seed.render().image, b = variant.render().image;
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += a.pixels[i] != b.pixels[i];
    EXPECT_EQ(differing, 0u);
}

TEST(Raster, ShaderSnippetsKeepTheFilesLineNumbersAndUnknownIncludesAreRefused) {
    // The built-in shaders share key_light.glsl and fill_lights.glsl through #include lines that
    // shader_sources.cpp expands; a compile error after them must still name the file's own line.
    std::string text = readTextFile(sourceDir() + "/toon/raster/shaders/toon.frag", "shader");
    // Before the default variant's first function (toon.frag's other variants are preprocessed away).
    const std::size_t mainAt = text.find("void calcularColor(");
    ASSERT_NE(mainAt, std::string::npos);
    const int mainLine = int(std::count(text.begin(), text.begin() + std::ptrdiff_t(mainAt), '\n')) + 1;
    ASSERT_GT(mainLine, 30);  // after both #include lines
    text.insert(mainAt, "this is not GLSL;\n");
    TempDir folder;
    std::filesystem::copy_file(sourceDir() + "/toon/raster/shaders/phong.vert", folder.file("phong.vert"));
    writeTextFile(folder.file("phong.frag"), text);
    RasterOptions options;
    options.shaderFolder = folder.path();
    const Scene scene = loadAtSize(sourceDir() + "/scenes/default.json", 32, 18);
    try {
        raster::RasterRenderer(scene, options).render();
        FAIL() << "a broken shader compiled";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("0:" + std::to_string(mainLine) + "("), std::string::npos) << e.what();
    }
    writeTextFile(folder.file("phong.frag"), "#version 330 core\n#include \"lights.glsl\"\nvoid main() {}\n");
    try {
        raster::RasterRenderer(scene, options).render();
        FAIL() << "an unknown include was accepted";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), folder.file("phong.frag") +
                                             ": #include \"lights.glsl\": the shaders can include key_light.glsl and fill_lights.glsl only");
    }
}

TEST(Raster, NonSeedPresetsUseTheVariantAndItsThresholds) {
    Scene scene = sphereScene();
    EXPECT_TRUE(raster::isSeedShading(scene.toon));
    scene.toon.bandThreshold = 0.9f;  // nearly everything falls to the low band
    EXPECT_FALSE(raster::isSeedShading(scene.toon));
    raster::RasterRenderer low(scene);
    EXPECT_NE(low.setup().colorProgram.find("built-in toon.frag"), std::string::npos);
    const Image8 lowImage = low.render().image;
    const Image8 seedImage = raster::RasterRenderer(sphereScene()).render().image;
    // The centre is mid band for the seed (intensity 0.81) and low band at 0.9.
    const std::uint8_t* a = seedImage.at(80, 60);
    const std::uint8_t* b = lowImage.at(80, 60);
    EXPECT_GT(int(a[0]) + a[1] + a[2], int(b[0]) + b[1] + b[2] + 30);
}

TEST(Raster, MultisamplingBlendsOnlyEdgePixels) {
    Scene scene = sphereScene();
    const Image8 single = raster::RasterRenderer(scene).render().image;
    scene.image.samples = 2;
    const Image8 multi = raster::RasterRenderer(scene).render().image;
    std::size_t changed = 0, changedInside = 0;
    for (int y = 0; y < single.height; ++y)
        for (int x = 0; x < single.width; ++x) {
            const std::size_t i = std::size_t(y) * single.width + x;
            if (maxChannelDiff(single, multi, i) <= 2) continue;
            ++changed;
            const float dx = x + 0.5f - 80.0f, dy = y + 0.5f - 60.0f;
            changedInside += std::sqrt(dx * dx + dy * dy) < 20.0f;  // far inside the sphere's disc, away from bands
        }
    EXPECT_GT(changed, 50u);       // the outline is anti-aliased
    EXPECT_EQ(changedInside, 0u);  // the interior is not
}

TEST(Raster, ProbeReportsTheObjectTriangleIntensityAndFacing) {
    Scene scene = sphereScene(161, 121);
    RasterOptions options;
    options.probe = true;
    raster::RasterRenderer renderer(scene, options);
    const raster::RasterProbe probe = renderer.renderProbe();
    ASSERT_EQ(probe.width, 161);
    const std::size_t centre = std::size_t(60) * 161 + 80;
    EXPECT_EQ(probe.object[centre], 0u);
    EXPECT_LT(probe.primitive[centre], scene.objects[0].mesh->triangleCount());
    EXPECT_NEAR(probe.facing[centre], 1.0f, 1e-3f);
    const glm::vec3 l = glm::normalize(glm::vec3(scene.camera.view() * scene.keyLight().seedPosition()));
    EXPECT_NEAR(probe.intensity[centre], std::fmax(0.0f, l.z), 2e-3f);
    EXPECT_EQ(probe.object[0], kNoHit);
    EXPECT_EQ(probe.primitive[0], kNoHit);
    // Depth: gl_FragCoord.z, what the tracer's record computes for its hit (a few float steps of
    // 2^-24 apart), and 1, the cleared depth buffer, for background.
    const Framebuffer traced = renderScene(scene);
    EXPECT_GT(probe.depth[centre], 0.5f);
    EXPECT_LT(probe.depth[centre], 1.0f);
    EXPECT_NEAR(probe.depth[centre], traced.records[centre].depth, 8.0f / 16777216.0f);
    EXPECT_EQ(probe.depth[0], 1.0f);
    EXPECT_EQ(traced.records[0].depth, 1.0f);
    EXPECT_THROW(raster::RasterRenderer(scene).renderProbe(), Error);  // not asked for
}

TEST(Raster, TwoRenderersInOneProcessKeepWorking) {
    const Scene scene = sphereScene();
    auto first = std::make_unique<raster::RasterRenderer>(scene);
    const Image8 a = first->render().image;
    {
        raster::RasterRenderer second(scene);
        EXPECT_EQ(second.render().image.pixels, a.pixels);
    }
    // The second one's destruction must not have terminated the shared EGL display.
    EXPECT_EQ(first->render().image.pixels, a.pixels);
    first.reset();
    EXPECT_EQ(raster::RasterRenderer(scene).render().image.pixels, a.pixels);
}

TEST(Raster, AFramebufferAboveTheDriverLimitIsAnErrorNamingIt) {
    const Scene scene = sphereScene(40000, 4);
    try {
        raster::RasterRenderer renderer(scene);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("test scene: image: 40000x4 is larger than this OpenGL driver's limit"), std::string::npos)
            << e.what();
    }
}

TEST(Raster, ShaderFolderErrorsNameTheFile) {
    TempDir folder;
    RasterOptions options;
    options.shaderFolder = folder.path();
    try {
        raster::RasterRenderer renderer(sphereScene(), options);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(folder.file("phong.vert")), std::string::npos) << e.what();
    }
    options.shaderFolder = folder.file("missing");
    EXPECT_THROW(raster::RasterRenderer(sphereScene(), options), Error);
}

TEST(Raster, LinkErrorsCarryTheDriversLog) {
    // A fragment shader whose input has another type than the vertex shader's output: each stage
    // compiles, the program does not link.
    TempDir folder;
    raster::writeSeedShaders(folder.path());
    writeText(folder.file("phong.frag"), "#version 330 core\nin vec4 fragNormal;\nout vec4 fragColor;\n"
                                         "void main() { fragColor = fragNormal; }\n");
    RasterOptions options;
    options.shaderFolder = folder.path();
    try {
        raster::RasterRenderer renderer(sphereScene(), options);
        FAIL() << "expected a link error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("GLSL link error"), std::string::npos) << what;
        EXPECT_NE(what.find("fragNormal"), std::string::npos) << what;
    }
}

TEST(Raster, WrittenSeedShadersAreTheBuiltInOnes) {
    TempDir folder;
    raster::writeSeedShaders(folder.path());
    const raster::ShaderPair written = raster::loadShaderFolder(folder.path());
    const raster::ShaderPair builtin = raster::builtinShaders(ToonPreset{});
    EXPECT_EQ(written.vertex.text, builtin.vertex.text);
    EXPECT_EQ(written.fragment.text, builtin.fragment.text);
    // The seed's literals, which isSeedShading relies on, are in the built-in fragment shader.
    for (const char* line : {"if (silueta <= 0.2) {aux = vec3(0,0,0);}", "if (intensidad>0.97 ){aux*=shininess;}",
                             "if (intensidad>0.2 && intensidad<0.97){color =aux*0.7;}", "else {color=aux *0.3;}"})
        EXPECT_NE(builtin.fragment.text.find(line), std::string::npos) << line;
}

TEST(Raster, ProbeFallsBackToTheBuiltInVertexShaderWhenTheUsersLacksTheSeedOutputs) {
    EXPECT_TRUE(raster::declaresSeedOutputs(raster::builtinShaders(ToonPreset{}).vertex));
    TempDir folder;
    raster::writeSeedShaders(folder.path());
    // A vertex shader of its own: positions only, no fragNormal/fragPosition/lightVSPosition.
    writeText(folder.file("phong.vert"),
              "#version 330 core\nin vec3 vertexPosition;\nuniform mat4 modelMatrix;\nuniform mat4 viewMatrix;\n"
              "uniform mat4 projectionMatrix;\n// out vec3 fragNormal; out vec3 fragPosition;\n/* out vec4 lightVSPosition; */\n"
              "void main() { gl_Position = projectionMatrix * viewMatrix * modelMatrix * vec4(vertexPosition, 1.0); }\n");
    writeText(folder.file("phong.frag"), "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n");
    EXPECT_FALSE(raster::declaresSeedOutputs(raster::loadShaderFolder(folder.path()).vertex));
    RasterOptions options;
    options.shaderFolder = folder.path();
    options.probe = true;
    const Scene scene = sphereScene(161, 121);
    raster::RasterRenderer renderer(scene, options);
    EXPECT_NE(renderer.setup().probeProgram.find("built-in phong.vert"), std::string::npos) << renderer.setup().probeProgram;
    ASSERT_EQ(renderer.setup().notes.size(), 1u);
    EXPECT_NE(renderer.setup().notes[0].find(folder.file("phong.vert")), std::string::npos);
    const raster::RasterProbe probe = renderer.renderProbe();
    EXPECT_EQ(probe.object[std::size_t(60) * 161 + 80], 0u);
    const Image8 image = renderer.render().image;
    const std::uint8_t* centre = image.at(80, 60);
    EXPECT_EQ(centre[0], 255);
    EXPECT_EQ(centre[1], 0);
}
