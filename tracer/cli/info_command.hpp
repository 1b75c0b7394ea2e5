#pragma once
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray info MESH [--crease-angle DEG] [--json] [--verbose]: what a mesh file holds as a surface
// (vertex and triangle counts, border, non-manifold and crease edges, closedness, volume, bounds).
void addInfoCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
