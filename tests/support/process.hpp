#pragma once
// The one way the tests run programs: the celray binary the way a user's shell does (under resource
// limits, as an unprivileged user, or in the background to be interrupted) and other tools. Exit
// status and signal are told apart from waitpid(), never guessed from a number.
#include <cstddef>
#include <string>
#include <vector>

namespace celray::testing {

// The celray executable under test.
std::string celrayExe();

struct Outcome {
    int exitCode = -1;       // -1 when ended by a signal
    int signal = 0;
    double seconds = 0.0;    // wall time
    std::string output;      // stdout and stderr together
    std::size_t peakRssBytes = 0;  // the largest resident set of the process and what it waited for
    std::vector<std::string> lines() const;
};

// Runs `sh -c script` with CELRAY set to the executable (use "$CELRAY" in the script), killing it
// after timeoutSeconds.
Outcome runShell(const std::string& script, double timeoutSeconds = 60.0);

// Runs the celray executable with the given argument string (shell-quoted by the caller).
Outcome runCelray(const std::string& arguments, double timeoutSeconds = 120.0);

// Prefix for a command that must run without root's right to read and write anything: empty for
// an ordinary user, a setpriv call to the "nobody" user for root.
std::string unprivileged();

// A celray process started in the background with output to a file; interrupt() sends a signal.
class Background {
public:
    explicit Background(const std::vector<std::string>& arguments);
    ~Background();
    void signal(int number);
    // Waits until the process has installed a handler for `number` (so the test measures celray's
    // handling, not the moments before main() runs); false on timeout or if it ended.
    bool waitUntilCatching(int number, double timeoutSeconds);
    // Waits at most timeoutSeconds; false if it is still running (it is then killed).
    bool wait(double timeoutSeconds, Outcome& outcome);
    // The process id (-1 once waited for): to stop and resume it at a chosen moment.
    int pid() const { return pid_; }

private:
    int pid_ = -1;
    std::string log_;
};

}  // namespace celray::testing
