#pragma once
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray bench [SCENE] [--series 10k,100k,1m,10m] [--repeat N] [--csv F] [--plot F] [--explore] ...
void addBenchCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
