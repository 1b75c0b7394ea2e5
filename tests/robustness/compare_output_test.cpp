// `compare -o DIR` replaces its six files as a set: a write that fails part way (a file-size limit
// standing in for a full disk) or an interrupt at any moment leaves DIR with the previous set
// whole, or the whole new one, never a mix; a failed write says why; nothing temporary stays.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"

using namespace celray::testing;

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kSet = {"diff.png", "raster.png", "report.html", "report.json", "side_by_side.png", "trace.png"};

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

// The previous set: each file holds "old <name>".
void writeOldSet(const std::string& folder) {
    for (const std::string& name : kSet) writeText(folder + "/" + name, "old " + name);
}

// How many files of the set are still the old ones (0: the new set, 6: the old one).
int oldFiles(const std::string& folder) {
    int old = 0;
    for (const std::string& name : kSet) old += readText(folder + "/" + name) == "old " + name;
    return old;
}

std::vector<std::string> withNotes(std::vector<std::string> names) {
    names.push_back("notes.txt");
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST(CompareOutput, AWriteFailingPartWayLeavesTheOldSetWholeAndSaysWhy) {
    TempDir dir;
    const std::string folder = dir.file("cmp");
    fs::create_directory(folder);
    writeOldSet(folder);
    writeText(folder + "/notes.txt", "mine");
    // 50 kB: the PNGs (at most 35 kB at this size) and report.json fit, report.html (about 73 kB,
    // the images inline) does not, as if the disk filled up at the last file.
    const Outcome r = runShell("exec prlimit --fsize=50000 \"$CELRAY\" compare " + defaultScene() + " --size 320x240 -o " + folder);
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_EQ(r.output, "celray: " + folder + "/report.html: write failed (File too large)\n");
    EXPECT_EQ(oldFiles(folder), 6) << "the old set must stay whole";
    EXPECT_EQ(entries(folder), withNotes(kSet)) << "no temporary folder or file left";
    EXPECT_EQ(readText(folder + "/notes.txt"), "mine");

    // Without the limit the new set replaces the old one, and the user's file stays.
    const Outcome again = runCelray("compare " + defaultScene() + " --size 320x240 -o " + folder);
    EXPECT_EQ(again.exitCode, 0) << again.output;
    EXPECT_EQ(oldFiles(folder), 0);
    EXPECT_EQ(entries(folder), withNotes(kSet));
}

TEST(CompareOutput, AnInterruptAtAnyMomentLeavesTheOldSetOrTheNewOne) {
    TempDir dir;
    const std::string folder = dir.file("cmp");
    fs::create_directory(folder);
    const std::vector<std::string> args = {"compare", defaultScene(), "--size", "960x720", "-o", folder};
    double total = 0.0;
    {
        Background whole(args);
        ASSERT_TRUE(whole.waitUntilCatching(SIGINT, 30));
        const auto start = std::chrono::steady_clock::now();
        Outcome r;
        ASSERT_TRUE(whole.wait(120, r));
        ASSERT_EQ(r.exitCode, 0) << r.output;
        total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    // Late fractions: the writes are the end of the run.
    for (const double fraction : {0.7, 0.85, 0.93, 0.98}) {
        writeOldSet(folder);
        Background compare(args);
        ASSERT_TRUE(compare.waitUntilCatching(SIGINT, 30));
        std::this_thread::sleep_for(std::chrono::duration<double>(fraction * total));
        compare.signal(SIGINT);
        Outcome r;
        ASSERT_TRUE(compare.wait(30, r));
        EXPECT_EQ(r.signal, 0) << r.output;
        const int old = oldFiles(folder);
        EXPECT_TRUE(old == 0 || old == 6) << old << " of 6 files old after an interrupt at " << fraction;
        EXPECT_EQ(r.exitCode == 130, old == 6) << "exit " << r.exitCode << " with " << old << " old files: " << r.output;
        EXPECT_EQ(entries(folder), kSet) << "a temporary left at " << fraction;
    }
}

TEST(CompareOutput, TheTemporaryFolderOfAnEndedProcessIsRemoved) {
    TempDir dir;
    const std::string folder = dir.file("cmp");
    fs::create_directory(folder);
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    const std::string stale = folder + "/.celray-tmp-" + std::to_string(child);
    fs::create_directory(stale);
    writeText(stale + "/raster.png", "partial");
    const Outcome r = runCelray("compare " + defaultScene() + " --size 160x120 -o " + folder);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(entries(folder), kSet);
}
