#pragma once
// What every celray subcommand shares: stage timing, warnings, the size option and the guard
// against writing over an input (Ctrl-C: interrupt.hpp; the status line: terminal_progress.hpp).
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <celray/scene.hpp>
#include <celray/scene_file.hpp>
#include "tracer/cli/interrupt.hpp"
#include "tracer/cli/terminal_progress.hpp"

namespace celray::cli {

// Parses "WxH"; throws UsageError on anything else and on a side above kMaxImageSide.
void parseSize(const std::string& text, int& width, int& height);

// Whether two paths name one file, existing or not: the folders resolved (symbolic links, "..")
// with the names compared, or one file reached by two links.
bool samePath(const std::string& a, const std::string& b);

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

// With --verbose, one note naming the keys the scene set that its preset's shading never reads:
// "celray: note: <scene>: the seed preset ignores light.color (later presets may use them)".
void noteIgnoredKeys(const LoadedScene& loaded, bool verbose);

}  // namespace celray::cli
