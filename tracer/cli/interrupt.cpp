#include "tracer/cli/interrupt.hpp"

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include <unistd.h>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "tracer/cli/terminal_progress.hpp"

namespace celray::cli {

namespace {

std::atomic<bool> interrupted{false};
timer_t graceTimer;
bool graceTimerReady = false;
long graceMilliseconds = kInterruptGraceMilliseconds;  // read once at install: the handler may not call getenv

// CELRAY_INTERRUPT_GRACE=SECONDS (0.1 to 3600) for a write that needs longer than the default, say
// to a slow network disk or on a machine loaded far past its cores; anything else keeps 2 s.
long graceFromEnvironment() {
    const char* text = std::getenv("CELRAY_INTERRUPT_GRACE");
    if (!text || !*text) return kInterruptGraceMilliseconds;
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (*end != '\0' || !(seconds >= 0.1 && seconds <= 3600.0)) return kInterruptGraceMilliseconds;
    return long(seconds * 1000.0);
}

// Only async-signal-safe calls: unlink (inside removeTemporaryFilesNow), write and _exit.
// `afterProgress` starts with the newline that ends a status line, skipped when none is shown.
void endNow(const char* afterProgress) {
    removeTemporaryFilesNow();
    const char* message = ProgressLine::shownFromSignal() ? afterProgress : afterProgress + 1;
    const ssize_t written = ::write(STDERR_FILENO, message, std::strlen(message));
    (void)written;
    ::_exit(kInterruptedExit);
}

extern "C" void onInterrupt(int) {
    if (interrupted.exchange(true)) endNow("\ncelray: interrupted\n");  // the second signal: the user means it
    if (graceTimerReady) {
        itimerspec grace{};
        grace.it_value.tv_sec = graceMilliseconds / 1000;
        grace.it_value.tv_nsec = (graceMilliseconds % 1000) * 1000000L;
        timer_settime(graceTimer, 0, &grace, nullptr);  // async-signal-safe
    } else {
        endNow("\ncelray: interrupted\n");
    }
}

// Said apart from a stop at a checkpoint, so a stage that does not check often enough shows.
extern "C" void onGraceOver(int) { endNow("\ncelray: interrupted (a stage did not stop within the grace period; ended at once)\n"); }

}  // namespace

void installInterruptHandler() {
    graceMilliseconds = graceFromEnvironment();
    struct sigaction grace {};
    grace.sa_handler = onGraceOver;
    sigemptyset(&grace.sa_mask);
    sigaction(SIGALRM, &grace, nullptr);
    sigevent event{};
    event.sigev_notify = SIGEV_SIGNAL;
    event.sigev_signo = SIGALRM;
    graceTimerReady = timer_create(CLOCK_MONOTONIC, &event, &graceTimer) == 0;

    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    // A closed terminal (HUP), a reader gone from a pipe (PIPE) and Ctrl-backslash (QUIT) end the run the
    // way Ctrl-C does, cleanly, instead of killing it with its temporaries in place.
    for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT}) sigaction(signal, &action, nullptr);
    // A file-size limit (ulimit -f) is a write error with its reason, "File too large" (EFBIG),
    // which the atomic writer handles like a full disk, not a signal that kills the process.
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGXFSZ, &ignore, nullptr);
}

const std::atomic<bool>& interruptFlag() { return interrupted; }

void throwIfInterrupted() {
    if (interrupted.load()) throw Error("interrupted");
}

}  // namespace celray::cli
