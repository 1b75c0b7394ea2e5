// --threads N runs N workers whatever the CPU set (taskset, cgroups) allows, so a determinism check
// pinned to one core still exercises N workers' tile order; --verbose says how many ran.
#include <fstream>

#include <sched.h>

#include <gtest/gtest.h>

#include "tests/support/process.hpp"
#include "tests/support/test_support.hpp"

using namespace celray::testing;

namespace {

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Pins this process, and so every program it starts, to its first allowed CPU, as `taskset -c`
// does; restores the previous set when done.
class PinnedToOneCpu {
public:
    PinnedToOneCpu() {
        EXPECT_EQ(sched_getaffinity(0, sizeof previous_, &previous_), 0);
        int first = 0;
        while (first < CPU_SETSIZE && !CPU_ISSET(first, &previous_)) ++first;
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(first, &one);
        EXPECT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
    }
    ~PinnedToOneCpu() { sched_setaffinity(0, sizeof previous_, &previous_); }

private:
    cpu_set_t previous_{};
};

}  // namespace

TEST(ThreadCount, FourThreadsOnOneCpuRunFourAndGiveTheOneThreadImage) {
    TempDir dir;
    const std::string render = "exec \"$CELRAY\" render " + sourceDir() + "/scenes/default.json --size 320x200 --shadows --verbose ";
    const PinnedToOneCpu pinned;
    const Outcome one = runShell(render + "--threads 1 -o " + dir.file("one.png"));
    ASSERT_EQ(one.exitCode, 0) << one.output;
    EXPECT_NE(one.output.find(", 1 threads\n"), std::string::npos) << one.output;
    for (const int threads : {4, 7}) {
        const std::string output = dir.file(std::to_string(threads) + ".png");
        const Outcome r = runShell(render + "--threads " + std::to_string(threads) + " -o " + output);
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_NE(r.output.find(", " + std::to_string(threads) + " threads\n"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("TBB Warning"), std::string::npos) << r.output;
        EXPECT_TRUE(readBytes(output) == readBytes(dir.file("one.png"))) << threads << " threads on one CPU";
    }
}
