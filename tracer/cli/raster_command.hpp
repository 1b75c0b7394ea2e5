#pragma once
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray raster SCENE -o OUT [--raster-shaders DIR] [--gl-platform auto|device|surfaceless] ...
void addRasterCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
