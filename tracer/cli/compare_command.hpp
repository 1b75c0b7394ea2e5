#pragma once
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray compare SCENE -o DIR [--raster-shaders DIR] [--trace-scene FILE] ...; exit 1 when any
// pixel difference is unexplained.
void addCompareCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
