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

std::string bytesOf(const std::vector<glm::vec4>& color) {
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
