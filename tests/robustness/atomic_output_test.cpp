// Outputs are atomic: a failed or interrupted run leaves the previous file at the target untouched
// and nothing else behind; celray never writes over an input; Ctrl-C ends a render promptly.
#include <algorithm>
#include <csignal>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"
#include <celray/image_file.hpp>

using namespace celray;
using namespace celray::testing;

namespace fs = std::filesystem;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> entries(const std::string& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string defaultScene() { return sourceDir() + "/scenes/default.json"; }

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A render long enough to be interrupted in any stage: large, 8x8 samples, shadows.
std::vector<std::string> longRender(const std::string& output) {
    return {"render", defaultScene(), "--size", "3000x2000", "--samples", "8", "--shadows", "-o", output};
}

// What an interrupted run must leave: exit 130, one line, the previous file as it was, nothing else.
void expectCleanInterrupt(const Outcome& r, const std::string& folder, const std::string& output, const std::string& previous) {
    EXPECT_EQ(r.signal, 0) << "ended by signal " << r.signal << ":\n" << r.output;
    EXPECT_EQ(r.exitCode, 130) << r.output;
    EXPECT_NE(r.output.find("celray: interrupted"), std::string::npos) << r.output;
    EXPECT_TRUE(readText(output) == previous) << "the previous file at the target must be untouched";
    EXPECT_EQ(entries(folder), std::vector<std::string>{fs::path(output).filename().string()}) << "no partial or temporary file";
}

}  // namespace

TEST(AtomicOutput, CtrlCStopsARenderPromptlyAndLeavesThePreviousFile) {
    TempDir dir;
    const std::string output = dir.file("image.png");
    writeText(output, "previous image");
    Background celray(longRender(output));
    ASSERT_TRUE(celray.waitUntilCatching(SIGINT, 30));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // well into tracing
    celray.signal(SIGINT);
    Outcome r;
    ASSERT_TRUE(celray.wait(20, r)) << "still running 20 s after Ctrl-C";
    // Promptly means at the render's next checkpoint, not by the grace period's forced exit: said
    // by the process itself, so the check holds however loaded the machine is.
    EXPECT_EQ(r.output.find("grace period"), std::string::npos) << "the render did not stop at a checkpoint: " << r.output;
    expectCleanInterrupt(r, dir.path(), output, "previous image");
}

TEST(AtomicOutput, InterruptInEveryStageLeavesNoPartialFile) {
    TempDir dir;
    const std::string output = dir.file("image.png");
    // Early (start-up, loading), middle (building, tracing); SIGTERM is handled as SIGINT.
    const std::pair<int, int> cases[] = {{20, SIGINT}, {150, SIGINT}, {400, SIGTERM}, {900, SIGINT}};
    for (const auto& [milliseconds, signal] : cases) {
        writeText(output, "previous image");
        Background celray(longRender(output));
        ASSERT_TRUE(celray.waitUntilCatching(signal, 30));
        std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds));
        celray.signal(signal);
        Outcome r;
        ASSERT_TRUE(celray.wait(20, r));
        EXPECT_EQ(r.output.find("grace period"), std::string::npos)
            << "signal " << signal << " after " << milliseconds << " ms: no checkpoint stopped the stage: " << r.output;
        expectCleanInterrupt(r, dir.path(), output, "previous image");
    }
}

TEST(AtomicOutput, InterruptWhileWritingLeavesEitherTheOldOrTheWholeNewFile) {
    TempDir dir;
    const std::string output = dir.file("image.exr");
    // A quick trace and a large float image: the write is a large part of the run.
    const std::vector<std::string> args = {"render", defaultScene(), "--size", "2400x1600", "-o", output};
    double total = 0.0;  // from the handler's installation to the end
    {
        Background whole(args);
        ASSERT_TRUE(whole.waitUntilCatching(SIGINT, 30));
        const auto start = std::chrono::steady_clock::now();
        Outcome r;
        ASSERT_TRUE(whole.wait(120, r));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        total = since(start);
    }
    const Image8 complete = readImage8(output);
    for (double fraction : {0.5, 0.7, 0.85, 0.95, 1.05}) {
        writeText(output, "previous image");
        Background celray(args);
        ASSERT_TRUE(celray.waitUntilCatching(SIGINT, 30));
        std::this_thread::sleep_for(std::chrono::duration<double>(fraction * total));
        celray.signal(SIGINT);
        Outcome r;
        ASSERT_TRUE(celray.wait(20, r));
        EXPECT_EQ(r.signal, 0) << r.output;
        EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"image.exr"}) << "no temporary left at " << fraction;
        EXPECT_TRUE(r.exitCode == 130 || r.exitCode == 0) << r.output;
        // The signal may land after the rename and before the exit, so 130 can come with the new
        // file; what must never be there is anything but the old file or the whole new one.
        if (readText(output) != "previous image") {
            const Image8 written = readImage8(output);  // complete, or reading it would fail
            EXPECT_TRUE(written.pixels == complete.pixels) << "a partial image at " << fraction;
        } else {
            EXPECT_EQ(r.exitCode, 130) << "exit 0 but the old file is still there";
        }
    }
}

TEST(AtomicOutput, FailedWriteLeavesThePreviousFileAndNoTemporary) {
    TempDir dir;
    const std::string output = dir.file("image.png");
    writeText(output, "previous image");
    // A file-size limit makes the write fail part way, as a full disk would (with SIGXFSZ
    // ignored, write() returns EFBIG instead of killing the process).
    const Outcome r = runShell("trap '' XFSZ; ulimit -f 4; exec \"$CELRAY\" render " + defaultScene() + " --size 256x256 -o " + output);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.lines()[0].rfind("celray: " + output + ": ", 0), 0u) << r.lines()[0];
    EXPECT_TRUE(readText(output) == "previous image");
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"image.png"});
}

TEST(AtomicOutput, UnwritableOrMissingFoldersAreRefusedBeforeRendering) {
    TempDir dir;
    fs::permissions(dir.path(), fs::perms::all);
    const std::string locked = dir.file("locked");
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                                fs::perms::others_read | fs::perms::others_exec);
    Outcome r = runShell(celray::testing::unprivileged() + "\"$CELRAY\" render " + defaultScene() + " -o " + locked + "/a.png");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ASSERT_EQ(r.lines().size(), 1u) << r.output;
    EXPECT_EQ(r.lines()[0], "celray: " + locked + "/a.png: the folder " + locked + " is not writable");
    EXPECT_TRUE(entries(locked).empty());

    r = runShell("exec \"$CELRAY\" render " + defaultScene() + " -o " + dir.file("no/such/a.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output, "celray: " + dir.file("no/such/a.png") + ": the folder " + dir.file("no/such") + " does not exist\n");

    fs::create_directory(dir.file("folder.png"));
    r = runShell("exec \"$CELRAY\" render " + defaultScene() + " -o " + dir.file("folder.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output, "celray: " + dir.file("folder.png") + ": is a folder, not an image file\n");
}

TEST(AtomicOutput, NeverWritesOverAnInput) {
    TempDir dir;
    const std::string mesh = dir.file("cube.obj");
    const std::string cube = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    writeText(mesh, cube);
    // An output name that resolves to the input (a symbolic link) is refused, and the input stays.
    fs::create_symlink(mesh, dir.file("out.png"));
    const Outcome r = runShell("exec \"$CELRAY\" render " + mesh + " -o " + dir.file("out.png"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output, "celray: " + dir.file("out.png") + ": refusing to write over an input mesh file\n");
    EXPECT_EQ(readText(mesh), cube);
    EXPECT_TRUE(fs::is_symlink(dir.file("out.png")));
}

// Ctrl-C goes through the ordinary unwinding path: the bench's scratch folders (meshes it
// generated, the start-up rows' files) and the temporary of a mesh being written are removed by
// their owners. Interrupted while writing the sphere, while measuring it and (on a quiet machine,
// where the measuring takes about a second) during the start-up rows, whose child runs and render
// are stopped by the interrupt too. The immediate exit (a second Ctrl-C, or a stage outlasting the
// grace period on a loaded machine) removes the registered scratch folders with their files.
TEST(AtomicOutput, CtrlCDuringTheBenchRemovesItsScratchFolder) {
    TempDir scratch, out;
    ::setenv("TMPDIR", scratch.path().c_str(), 1);  // the bench's scratch folder goes under TMPDIR
    // Twice: the second Ctrl-C ends the process at once, the path a slow machine takes when a stage
    // outlasts the grace period, so the folder must go whatever stage the signals find.
    for (const int signals : {1, 2})
        for (const int milliseconds : {60, 700, 1000, 1500}) {
            const std::string when = std::to_string(signals) + " Ctrl-C after " + std::to_string(milliseconds) + " ms: ";
            Background bench({"bench", "--series", "1m", "--repeat", "3", "--size", "640x360", "--csv", out.file("b.csv"),
                              "--plot", out.file("b.png")});
            ASSERT_TRUE(bench.waitUntilCatching(SIGINT, 30));
            std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds));
            bench.signal(SIGINT);
            if (signals == 2) {
                std::this_thread::sleep_for(std::chrono::milliseconds(50));  // two, not one pending
                bench.signal(SIGINT);
            }
            Outcome r;
            ASSERT_TRUE(bench.wait(20, r));
            EXPECT_EQ(r.signal, 0) << when << r.output;
            // A fast machine may have finished the work by then: that run ends 0 and says so.
            if (r.output.find("celray: interrupted after the work was complete") == std::string::npos) {
                EXPECT_EQ(r.exitCode, 130) << when << r.output;
            } else {
                EXPECT_EQ(r.exitCode, 0) << when << r.output;
            }
            EXPECT_NE(r.output.find("celray: interrupted"), std::string::npos) << when << r.output;
            for (const std::string& name : entries(scratch.path()))  // the test's own logs live there too
                EXPECT_NE(name.rfind("celray-bench-", 0), 0u) << when << "left behind: " << name;
            // Interrupted late, the CSV may be finished (and whole); never a partial file or temporary.
            for (const std::string& name : entries(out.path())) EXPECT_EQ(name.find(".celray-tmp-"), std::string::npos) << when << name;
        }
}
