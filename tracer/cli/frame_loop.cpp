#include "tracer/cli/frame_loop.hpp"

#include <chrono>
#include <cstdio>

#include "tracer/cli/interrupt.hpp"
#include "tracer/cli/terminal_progress.hpp"
#include "toon/base/timing.hpp"

namespace celray::cli {

void runFrames(const FramePlan& plan, bool skipExisting, const std::vector<std::string>& patterns, const FrameRenderer& render) {
    const std::string of = " of " + std::to_string(plan.last);
    double spent = 0.0;
    std::size_t rendered = 0;
    for (std::size_t index = 0; index < plan.frames.size(); ++index) {
        throwIfInterrupted();
        const int frame = plan.frames[index];
        std::vector<std::string> paths;
        // A still writes its names as given, as before sequences ('#' is an ordinary character there).
        for (const std::string& pattern : patterns) paths.push_back(plan.sequence ? framePath(pattern, frame) : pattern);
        const std::string name = "frame " + std::to_string(frame) + of;
        if (skipExisting && frameDone(paths)) {
            ProgressLine::note(name + ", skipped: " + paths.front() + " exists");
            continue;
        }
        std::string label = name;
        // The pace of the frames rendered so far; skipped frames cost nothing and do not count.
        if (rendered > 0) label += ", " + durationText(spent / double(rendered) * double(plan.frames.size() - index)) + " left";
        if (plan.sequence) ProgressLine::show(label);
        const auto start = std::chrono::steady_clock::now();
        render(frame, paths, label);
        const double seconds = secondsSince(start);
        spent += seconds;
        ++rendered;
        if (!plan.sequence) continue;
        char time[32];
        std::snprintf(time, sizeof time, "%.2f s", seconds);
        ProgressLine::note(name + ", " + time + " -> " + paths.front());
    }
}

}  // namespace celray::cli
