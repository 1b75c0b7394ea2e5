#include "tracer/cli/terminal_progress.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

#include <unistd.h>

#include <celray/error.hpp>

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
    std::fprintf(stderr, "\r\033[Kcelray: %s", printable(text).c_str());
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
    // Escaped here, where every lasting line passes: whatever input a message quotes, it stays
    // one line and sends the terminal no control sequence (a NUL no longer cuts it short either).
    const std::string line = "celray: " + printable(text) + "\n";
    std::fwrite(line.data(), 1, line.size(), stderr);
}

bool ProgressLine::shownFromSignal() { return shown.load(); }

}  // namespace celray::cli
