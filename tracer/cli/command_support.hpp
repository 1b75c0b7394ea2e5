#pragma once
// What every celray subcommand shares: Ctrl-C handling, terminal progress, stage timing, and
// the guard against writing over an input.
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <celray/scene.hpp>

namespace celray::cli {

// Installs SIGINT/SIGTERM handlers that end the process at once with kInterruptedExit, whatever
// stage it is in (loading, building, tracing, writing): they remove the temporary file of any
// write in progress first, and an output is only ever replaced by renaming a finished temporary,
// so an interrupted run leaves the previous file untouched and no partial file. The flag is set
// too, for code that polls it.
const std::atomic<bool>& interruptFlag();
void installInterruptHandler();
constexpr int kInterruptedExit = 130;

// A progress callback that redraws one line on stderr when it is a terminal, and does nothing otherwise.
std::function<void(double)> terminalProgress(const std::string& label);
void endProgressLine();

// Parses "WxH"; throws CLI-style std::invalid_argument on anything else.
void parseSize(const std::string& text, int& width, int& height);

// Throws Error when the output path is the scene file or one of its meshes.
void refuseToOverwriteInputs(const std::string& output, const Scene& scene);

class StageTimer {
public:
    void add(const std::string& stage, double seconds) { stages_.emplace_back(stage, seconds); }
    // "load 0.412 s, normals 0.031 s, ..." on stderr.
    void print(bool enabled) const;

private:
    std::vector<std::pair<std::string, double>> stages_;
};


void printWarnings(const std::vector<std::string>& warnings);

}  // namespace celray::cli
