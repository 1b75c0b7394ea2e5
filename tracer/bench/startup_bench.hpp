#pragma once
// The bench's start-up and image-write rows (issue 10): what a still costs outside the trace. The
// process start is timed from outside, as a user's shell sees it, by running the celray program.
#include <atomic>
#include <functional>
#include <string>

#include "tracer/bench/timing_summary.hpp"

namespace celray::bench {

struct StartupRows {
    TimingSummary version;        // `celray --version`: process start, main, exit
    TimingSummary firstRay;       // `celray render` of a one-triangle mesh at 1x1: start-up to the first traced ray, and a 1-pixel PNG
    int width = 0, height = 0;    // the written image's size
    TimingSummary pngWrite;       // writeImage to .png of a render of `scene` (8-bit conversion, encode, write, sync)
    double pngBytes = 0.0;        // the file's size
    double exrFirstSeconds = 0.0; // the first .exr write of the process: loads the image module
    TimingSummary exrWrite;       // later .exr writes
};

// Runs the program at `celray` (the running one: /proc/self/exe) `repeat` times for each start-up
// row, and times writing a render of `scene` at width x height into `folder`. `checkpoint` is called
// between any two runs and writes (the command line's throwIfInterrupted): the stage takes seconds,
// and a Ctrl-C must unwind through the caller's scratch folder rather than wait for it. `cancel`
// (the command line's interrupt flag) stops the render's build and trace and ends a child still
// running (SIGKILL: its files are in `folder`, which the caller removes), so no step outlasts it.
StartupRows measureStartup(const std::string& celray, const std::string& scene, int width, int height,
                           const std::string& folder, int repeat, const std::function<void()>& checkpoint = [] {},
                           const std::atomic<bool>* cancel = nullptr);

// The rows, aligned like the bench table ("start-up: --version (ms) ..." one per line).
std::string formatStartupRows(const StartupRows& rows);

}  // namespace celray::bench
