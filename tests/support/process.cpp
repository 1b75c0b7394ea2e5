#include "tests/support/process.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace celray::testing {

namespace {

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}  // (tests do not link the library's toon/base timing helper)

void decode(int status, Outcome& outcome) {
    if (WIFEXITED(status)) outcome.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) outcome.signal = WTERMSIG(status);
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Starts argv with stdout and stderr to `log`; returns the pid.
int spawn(const std::vector<std::string>& arguments, const std::string& log) {
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, STDIN_FILENO);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? int(pid) : -1;
}

// Polls for the child's end; kills it at the deadline.
bool waitFor(int pid, double timeoutSeconds, std::chrono::steady_clock::time_point start, Outcome& outcome) {
    for (;;) {
        int status = 0;
        struct rusage usage {};
        // wait4's usage covers the child and the descendants it waited for (the shell's celray).
        const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
        if (done == pid) {
            outcome.seconds = since(start);
            outcome.peakRssBytes = std::size_t(usage.ru_maxrss) * 1024;  // Linux counts kilobytes
            decode(status, outcome);
            return true;
        }
        if (since(start) > timeoutSeconds) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            outcome.seconds = since(start);
            decode(status, outcome);
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

std::string logPath() {
    static int counter = 0;
    return (std::filesystem::temp_directory_path() / ("celray-robustness-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(counter++) + ".log"))
        .string();
}

}  // namespace

std::string celrayExe() { return CELRAY_EXE; }

std::vector<std::string> Outcome::lines() const {
    std::vector<std::string> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

Outcome runShell(const std::string& script, double timeoutSeconds) {
    ::setenv("CELRAY", CELRAY_EXE, 1);
    const std::string log = logPath();
    Outcome outcome;
    const auto start = std::chrono::steady_clock::now();
    const int pid = spawn({"/bin/sh", "-c", script}, log);
    if (pid < 0) return outcome;
    waitFor(pid, timeoutSeconds, start, outcome);
    outcome.output = readAll(log);
    std::remove(log.c_str());
    return outcome;
}

Outcome runCelray(const std::string& arguments, double timeoutSeconds) {
    return runShell("exec \"$CELRAY\" " + arguments, timeoutSeconds);
}

std::string unprivileged() { return ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : ""; }

Background::Background(const std::vector<std::string>& arguments) : log_(logPath()) {
    std::vector<std::string> argv{CELRAY_EXE};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    pid_ = spawn(argv, log_);
}

Background::~Background() {
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        ::waitpid(pid_, &status, 0);
    }
    std::remove(log_.c_str());
}

void Background::signal(int number) {
    if (pid_ > 0) ::kill(pid_, number);
}

bool Background::waitUntilCatching(int number, double timeoutSeconds) {
    const auto start = std::chrono::steady_clock::now();
    while (pid_ > 0 && since(start) < timeoutSeconds) {
        // Linux reports the caught signals as a hexadecimal mask in /proc/<pid>/status.
        std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
        for (std::string line; std::getline(status, line);) {
            if (line.rfind("SigCgt:", 0) != 0) continue;
            const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
            if (mask & (1ULL << (number - 1))) return true;
        }
        if (!status.is_open() && ::kill(pid_, 0) != 0) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
}

bool Background::wait(double timeoutSeconds, Outcome& outcome) {
    if (pid_ <= 0) return false;
    const bool ended = waitFor(pid_, timeoutSeconds, std::chrono::steady_clock::now(), outcome);
    pid_ = -1;
    outcome.output = readAll(log_);
    return ended;
}

}  // namespace celray::testing
