#include "tracer/cli/terminal_progress.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include <unistd.h>

namespace celray::cli {

namespace {
std::atomic<bool> shown{false};
std::mutex lineMutex;  // progress callbacks come from worker threads

bool terminal() {
    static const bool isTerminal = ::isatty(STDERR_FILENO) != 0;
    return isTerminal;
}
}  // namespace

void ProgressLine::show(const std::string& text) {
    if (!terminal()) return;
    const std::lock_guard<std::mutex> lock(lineMutex);
    std::fprintf(stderr, "\r\033[Kcelray: %s", text.c_str());
    std::fflush(stderr);
    shown.store(true);
}

std::function<void(double)> ProgressLine::fraction(const std::string& label) {
    if (!terminal()) return {};
    return [label](double done) {
        char percent[16];
        std::snprintf(percent, sizeof percent, " %3d%%", int(done * 100.0));
        show(label + percent);
    };
}

void ProgressLine::clear() {
    const std::lock_guard<std::mutex> lock(lineMutex);
    if (shown.exchange(false)) {
        std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
    }
}

void ProgressLine::note(const std::string& text) {
    clear();
    std::fprintf(stderr, "celray: %s\n", text.c_str());
}

bool ProgressLine::shownFromSignal() { return shown.load(); }

}  // namespace celray::cli
