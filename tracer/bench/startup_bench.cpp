#include "tracer/bench/startup_bench.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/scene_file.hpp>
#include <celray/scene_validation.hpp>
#include <celray/trace.hpp>

namespace celray::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// posix_spawn (a vfork: no copy of this process's page tables to time) with output to /dev/null;
// wall time from before the spawn to after the wait, the whole process as a shell sees it. Its peak
// RSS is not reported: the kernel counts the spawning process's memory into a child's maximum.
// A Ctrl-C interrupts the wait (the handler has no SA_RESTART): with `cancel` set the child is
// killed and reaped, then `checkpoint` throws, so the interrupt is not held up by a child's run.
double runChild(const std::vector<std::string>& arguments, const std::function<void()>& checkpoint, const std::atomic<bool>* cancel) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const Clock::time_point start = Clock::now();
    pid_t pid = -1;
    const int failed = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (failed) throw Error("bench: cannot start " + arguments.front());
    int status = 0;
    for (;;) {
        if (cancel && cancel->load()) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
            checkpoint();
            throw Error("interrupted");
        }
        if (::waitpid(pid, &status, 0) >= 0) break;
        if (errno != EINTR) throw Error("bench: cannot wait for " + arguments.front() + " " + arguments[1]);
    }
    const double seconds = secondsSince(start);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("bench: " + arguments.front() + " " + arguments[1] + " failed");
    return seconds;
}

TimingSummary timeWrites(const Image& image, const std::string& path, int repeat, const std::function<void()>& checkpoint) {
    std::vector<double> seconds;
    for (int i = 0; i < repeat; ++i) {
        checkpoint();
        const Clock::time_point start = Clock::now();
        writeImage(image, path);
        seconds.push_back(secondsSince(start));
    }
    return summarize(seconds);
}

}  // namespace

StartupRows measureStartup(const std::string& celray, const std::string& scene, int width, int height,
                           const std::string& folder, int repeat, const std::function<void()>& checkpoint,
                           const std::atomic<bool>* cancel) {
    StartupRows rows;
    std::vector<double> version, firstRay;
    const std::string triangle = folder + "/startup_triangle.obj";
    {
        std::ofstream out(triangle);
        out << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    }
    const std::string pixel = folder + "/startup_pixel.png";
    for (int i = 0; i < repeat; ++i) {
        checkpoint();
        version.push_back(runChild({celray, "--version"}, checkpoint, cancel));
        firstRay.push_back(runChild({celray, "render", triangle, "--size", "1x1", "-o", pixel}, checkpoint, cancel));
    }
    rows.version = summarize(version);
    rows.firstRay = summarize(firstRay);

    SceneLoadOptions load;
    load.width = width;
    load.height = height;
    checkpoint();
    const Scene loaded = loadScene(scene, load);
    checkpoint();
    validateScene(loaded);
    BuildOptions build;
    build.cancel = cancel;
    const TraceScene traced(loaded, build);
    RenderOptions options;
    options.cancel = cancel;
    const Image image = render(loaded, traced, options);
    rows.width = image.width;
    rows.height = image.height;
    const std::string png = folder + "/startup_write.png", exr = folder + "/startup_write.exr";
    rows.pngWrite = timeWrites(image, png, repeat, checkpoint);
    rows.pngBytes = double(std::filesystem::file_size(png));
    rows.exrFirstSeconds = timeWrites(image, exr, 1, checkpoint).median;
    rows.exrWrite = timeWrites(image, exr, repeat, checkpoint);
    std::filesystem::remove(png);
    std::filesystem::remove(exr);
    std::filesystem::remove(pixel);
    std::filesystem::remove(triangle);
    return rows;
}

std::string formatStartupRows(const StartupRows& r) {
    const double pixels = double(r.width) * double(r.height);
    char text[1200];
    std::snprintf(text, sizeof text,
                  "%-36s %12.1f\n%-36s %12.1f\n"
                  "%-36s %12s\n%-36s %12.1f\n%-36s %12.0f\n%-36s %12.1f\n%-36s %12.1f\n%-36s %12.1f\n",
                  "start-up: celray --version (ms)", r.version.median * 1e3,
                  "start-up: to the first traced ray (ms)", r.firstRay.median * 1e3,
                  "image write: size", (std::to_string(r.width) + "x" + std::to_string(r.height)).c_str(),
                  "image write: PNG (ms)", r.pngWrite.median * 1e3,
                  "image write: PNG, RGB8 (MB/s)", pixels * 3.0 / r.pngWrite.median / 1e6,
                  "image write: PNG file (KiB)", r.pngBytes / 1024.0,
                  "image write: EXR, first: module (ms)", r.exrFirstSeconds * 1e3,
                  "image write: EXR, then (ms)", r.exrWrite.median * 1e3);
    return text;
}

}  // namespace celray::bench
