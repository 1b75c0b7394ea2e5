// Signals other than Ctrl-C end a run as cleanly as Ctrl-C does: a file-size limit (SIGXFSZ) is a
// write error with its reason, SIGHUP, SIGPIPE and SIGQUIT stop the work and remove the temporary,
// a signal that the output outlives does not turn the run into a failure, and the
// temporaries of a killed process are removed by the next write beside them.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <poll.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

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

// The id of a process that has ended (and was reaped): a writer killed before it could clean up.
int deadProcessId() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return int(child);
}

// The state letter of /proc/<pid>/stat: 'T' stopped, 'Z' ended, ' ' gone.
char processState(int pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const std::size_t close = text.rfind(')');
    return close == std::string::npos || close + 2 >= text.size() ? ' ' : text[close + 2];
}

// An environment variable set for the processes a test starts, removed again when it ends.
struct ScopedEnvironment {
    ScopedEnvironment(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
    ~ScopedEnvironment() { ::unsetenv(name_); }
    const char* name_;
};

}  // namespace

TEST(Signals, AFileSizeLimitIsAWriteErrorWithItsReasonInEveryFormat) {
    TempDir dir;
    for (const char* extension : {"png", "exr", "tif", "jpg"}) {
        const std::string output = dir.file(std::string("image.") + extension);
        writeText(output, "previous image");
        // No trap: celray itself must not die of SIGXFSZ (on its default action, exit 153 and the
        // temporary left in place).
        const Outcome r = runShell("exec prlimit --fsize=20000 \"$CELRAY\" render " + defaultScene() + " --size 800x600 -o " + output);
        EXPECT_EQ(r.signal, 0) << extension << ": " << r.output;
        EXPECT_EQ(r.exitCode, 1) << extension << ": " << r.output;
        EXPECT_EQ(r.output, "celray: " + output + ": write failed (File too large)\n") << extension;
        EXPECT_EQ(readText(output), "previous image") << extension;
        EXPECT_EQ(entries(dir.path()), std::vector<std::string>{fs::path(output).filename().string()}) << extension;
        fs::remove(output);
    }
}

TEST(Signals, HangupPipeAndQuitEndTheRunLikeCtrlC) {
    TempDir dir;
    const std::string output = dir.file("image.exr");
    for (const int number : {SIGHUP, SIGPIPE, SIGQUIT}) {
        for (const int milliseconds : {300, 1500}) {  // tracing; later, maybe writing
            writeText(output, "previous image");
            Background celray({"render", defaultScene(), "--size", "2400x1600", "--samples", "4", "-o", output});
            ASSERT_TRUE(celray.waitUntilCatching(number, 30)) << "signal " << number << " is not handled";
            std::this_thread::sleep_for(std::chrono::milliseconds(milliseconds));
            celray.signal(number);
            Outcome r;
            ASSERT_TRUE(celray.wait(20, r));
            EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << " after " << number;
            EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"image.exr"}) << "a temporary left after signal " << number;
            if (r.exitCode == 130) {
                EXPECT_NE(r.output.find("celray: interrupted"), std::string::npos) << r.output;
                EXPECT_EQ(readText(output), "previous image") << "signal " << number;
            } else {
                EXPECT_EQ(r.exitCode, 0) << "signal " << number << ": " << r.output;  // it had finished
            }
        }
    }
}

// An interrupt that comes once the image is being written: the encoder cannot stop half-way, so
// the write finishes (within the grace period) and the file is renamed into place. The run then
// succeeded and says so, exit 0 with a note, never exit 130 beside a new file. The process is
// stopped the moment its temporary appears (inotify), interrupted, and let go on.
TEST(Signals, AnInterruptWhileWritingThatLetsTheFileFinishExitsZero) {
    TempDir dir;
    const std::string output = dir.file("image.png");
    const int watch = ::inotify_init1(IN_CLOEXEC);
    ASSERT_GE(watch, 0);
    ASSERT_GE(::inotify_add_watch(watch, dir.path().c_str(), IN_CREATE), 0);
    // The grace period is wall time: on a machine loaded far past its cores the PNG's encoding may
    // outlast the default 2 s, and then the run rightly ends at once. This test is about a write
    // that finishes within it, so it gives the write a minute.
    ScopedEnvironment grace("CELRAY_INTERRUPT_GRACE", "60");
    Background celray({"render", defaultScene(), "--size", "2000x1500", "-o", output});
    ASSERT_TRUE(celray.waitUntilCatching(SIGINT, 30));
    bool writing = false;
    pollfd waiting{watch, POLLIN, 0};
    while (!writing && ::poll(&waiting, 1, 60000) == 1) {
        alignas(inotify_event) char buffer[4096];
        const ssize_t n = ::read(watch, buffer, sizeof buffer);
        for (ssize_t at = 0; at < n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if (event->len > 0 && std::string(event->name).rfind(".image.celray-tmp-", 0) == 0) writing = true;
            at += ssize_t(sizeof(inotify_event) + event->len);
        }
    }
    ::close(watch);
    ASSERT_TRUE(writing) << "the render never created its temporary";
    ::kill(celray.pid(), SIGSTOP);
    for (int i = 0; i < 2000 && processState(celray.pid()) != 'T'; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_EQ(processState(celray.pid()), 'T');
    ::kill(celray.pid(), SIGINT);
    ::kill(celray.pid(), SIGCONT);
    Outcome r;
    ASSERT_TRUE(celray.wait(30, r));
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 0) << "the file was written, yet: " << r.output;
    EXPECT_EQ(r.output, "celray: interrupted after the work was complete; its output is kept\n");
    EXPECT_EQ(readImage8(output).width, 2000);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"image.png"});
}

TEST(Signals, StaleTemporariesOfEndedProcessesAreRemovedBesideTheTarget) {
    TempDir dir;
    const std::string output = dir.file("image.png");
    const std::string stale = ".image.celray-tmp-" + std::to_string(deadProcessId()) + ".png";
    const std::string live = ".image.celray-tmp-" + std::to_string(::getpid()) + ".png";  // this test is alive
    const std::string otherTarget = ".other.celray-tmp-" + std::to_string(deadProcessId()) + ".png";
    const std::string notOurs = ".image.celray-tmp-notapid.png";
    for (const std::string& name : {stale, live, otherTarget, notOurs}) writeText(dir.file(name), "partial");
    const Outcome r = runCelray("render " + defaultScene() + " --size 64x48 -o " + output);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::vector<std::string> expected{live, otherTarget, notOurs, "image.png"};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(entries(dir.path()), expected) << "only the target's temporary of an ended process goes";
}
