#pragma once
// Ctrl-C (SIGINT), SIGTERM, SIGHUP, SIGPIPE and SIGQUIT for the command line (and SIGXFSZ, ignored
// so that a file-size limit fails the write with its reason instead of killing the process).
//
// The first signal asks the work to stop: it sets the flag that the render, the BVH build, the
// bench and every stage boundary poll, so the program unwinds through its ordinary error path
// (temporaries removed by the atomic writer, scratch folders by their owners) and exits with
// kInterruptedExit after one line, "celray: interrupted". A stage that cannot be stopped half-way
// (a mesh reader, an image encoder) gets a grace period; if the process is still running after it,
// or at a second signal, it ends at once: the temporaries of writes in progress are removed first,
// so even then no partial file is left and the previous file at the target is untouched.
#include <atomic>

namespace celray::cli {

constexpr int kInterruptedExit = 130;
constexpr long kInterruptGraceMilliseconds = 2000;

void installInterruptHandler();

// True once a signal has arrived; pass it as RenderOptions/BuildOptions/CompareOptions::cancel.
const std::atomic<bool>& interruptFlag();

// Throws Error("interrupted") once a signal has arrived: call it between stages.
void throwIfInterrupted();

}  // namespace celray::cli
