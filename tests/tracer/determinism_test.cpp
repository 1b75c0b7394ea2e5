// The same input gives byte-identical images for any thread count and any tile order, with and
// without shadows: every pixel depends only on its own rays, and nothing is summed across tiles.
#include <cstring>
#include <fstream>
#include <type_traits>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include "tracer/embree/renderer.hpp"
#include <celray/scene_file.hpp>
#include <celray/trace.hpp>

using namespace celray;
using namespace celray::testing;

namespace {

std::string bytesOf(const ColorPlane& color) {
    return std::string(reinterpret_cast<const char*>(color.data()), color.size() * sizeof(glm::vec4));
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A framebuffer is not an Image: passing or returning one where an Image is expected would copy
// the colour and silently drop the records and line planes, so it has to say image() or takeImage().
static_assert(!std::is_convertible_v<Framebuffer, Image>, "a Framebuffer must not slice into an Image");
static_assert(!std::is_convertible_v<Framebuffer&, const Image&>, "a Framebuffer must not bind to an Image");

}  // namespace

TEST(Determinism, TakingTheImageKeepsEveryPixelAndLeavesTheRecords) {
    Scene scene = loadScene(sourceDir() + "/scenes/default.json", SceneLoadOptions{});
    scene.image.width = 40;
    scene.image.height = 24;
    const TraceScene traced(scene);
    FramebufferOptions records;
    records.keepRecords = true;
    Framebuffer framebuffer = renderFramebuffer(scene, traced, RenderOptions{}, records);
    const std::string colour = bytesOf(framebuffer.color);
    const Image image = framebuffer.takeImage();
    EXPECT_EQ(image.width, 40);
    EXPECT_EQ(image.height, 24);
    EXPECT_TRUE(bytesOf(image.color) == colour);
    EXPECT_TRUE(bytesOf(render(scene, traced).color) == colour);
    EXPECT_EQ(framebuffer.records.size(), std::size_t(40 * 24));  // the records stay with the framebuffer
}

TEST(Determinism, ThreadsAndTileOrderDoNotChangeASingleBit) {
    SceneLoadOptions load;
    load.width = 150;  // not a multiple of the tile size: partial tiles at two edges
    load.height = 97;
    LoadedScene loaded = loadSceneFile(sourceDir() + "/scenes/many_objects.json", load);
    loaded.scene.image.samples = 2;
    const TraceScene traced(loaded.scene);
    for (const bool shadows : {false, true}) {
        Scene scene = loaded.scene;
        scene.shadows = shadows;
        RenderOptions options;
        options.threads = 1;
        const std::string reference = bytesOf(render(scene, traced, options).color);
        for (const int threads : {1, 2, 7}) {
            for (const bool shuffle : {false, true}) {
                options.threads = threads;
                FramebufferOptions order;
                order.order = shuffle ? TileOrder::Scrambled : TileOrder::Rows;
                const std::string image = bytesOf(renderFramebuffer(scene, traced, options, order).color);
                EXPECT_TRUE(image == reference) << "shadows " << shadows << ", " << threads << " threads, shuffled " << shuffle;
            }
        }
    }
}

TEST(Determinism, CommandLineFilesAreByteIdenticalForOneTwoAndSevenThreads) {
    TempDir dir;
    for (const char* extra : {"", "--shadows"}) {
        std::string reference;
        for (const int threads : {1, 2, 7}) {
            const std::string output = dir.file("t" + std::to_string(threads) + ".png");
            const auto r = celray::testing::runShell("exec \"$CELRAY\" render " + sourceDir() + "/scenes/default.json --size 200x120 " +
                                                        extra + " --threads " + std::to_string(threads) + " -o " + output);
            ASSERT_EQ(r.exitCode, 0) << r.output;
            const std::string bytes = readBytes(output);
            ASSERT_FALSE(bytes.empty());
            if (reference.empty()) reference = bytes;
            EXPECT_TRUE(bytes == reference) << threads << " threads " << extra;
        }
    }
}

// A frame's colour plane reuses the storage of the last one freed (celray/plane_allocator.hpp),
// stale pixels and all: a whole frame writes every pixel, and a windowed render's fresh plane is
// zeroed, so what a render gives never depends on the renders before it.
TEST(Determinism, AFrameReusesTheLastFreedPlaneAndNoneOfItsPixels) {
    Scene scene = loadScene(sourceDir() + "/scenes/default.json", SceneLoadOptions{});
    scene.image.width = 320;  // 1.2 MB of colour: a plane the allocator keeps
    scene.image.height = 240;
    const TraceScene traced(scene);
    RenderOptions windowed;
    windowed.window = PixelWindow{200, 20, 260, 70};
    const std::string first = bytesOf(render(scene, traced, windowed).color);
    const void* storage = nullptr;
    std::string whole;
    {
        Scene white = scene;
        white.image.background = glm::vec3(1.0f);  // every pixel of the freed plane differs from zero
        const Image frame = render(white, traced);
        storage = frame.color.data();
    }
    const Image again = render(scene, traced, windowed);
    EXPECT_EQ(static_cast<const void*>(again.color.data()), storage);  // the freed plane's storage
    EXPECT_TRUE(bytesOf(again.color) == first);
    const PixelWindow band = guardedWindow(scene, windowed.window);
    ASSERT_GT(band.x0, 16);  // the tiles that meet the band are traced whole: look beyond them
    EXPECT_EQ(again.at(band.x0 - 16, band.y0), glm::vec4(0.0f));  // not the white frame's pixel
    EXPECT_EQ(again.at(0, scene.image.height - 1), glm::vec4(0.0f));
    {
        const Image frame = render(scene, traced);
        whole = bytesOf(frame.color);
    }
    EXPECT_TRUE(bytesOf(render(scene, traced).color) == whole);  // into the reused plane: the same bytes
}
