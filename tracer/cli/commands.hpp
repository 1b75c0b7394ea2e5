#pragma once
// The celray command's sub-commands, each registered on the CLI11 app by its own file
// (<name>_command.cpp). A command sets exitCode when it fails; main returns it.
#include <CLI/CLI.hpp>

namespace celray::cli {

// celray render SCENE -o OUT [--size WxH] [--shadows] [--threads N] ...
void addRenderCommand(CLI::App& app, int& exitCode);

// celray raster SCENE -o OUT [--raster-shaders DIR] [--gl-platform auto|device|surfaceless] ...
void addRasterCommand(CLI::App& app, int& exitCode);

// celray compare SCENE -o DIR [--raster-shaders DIR] [--trace-scene FILE] ...; exit 1 when any
// pixel difference is unexplained.
void addCompareCommand(CLI::App& app, int& exitCode);

// celray bench [SCENE] [--series 10k,100k,1m,10m] [--repeat N] [--csv F] [--plot F] [--explore] ...
void addBenchCommand(CLI::App& app, int& exitCode);

// celray merge TILES... -o OUT: the tiles of one render (render --tile/--crop) joined into the
// frame, byte for byte the untiled render's file; refuses gaps, overlaps and mismatched tiles.
void addMergeCommand(CLI::App& app, int& exitCode);

// celray info MESH [--crease-angle DEG] [--json] [--verbose]: what a mesh file holds as a surface
// (vertex and triangle counts, border, non-manifold and crease edges, closedness, volume, bounds).
void addInfoCommand(CLI::App& app, int& exitCode);

}  // namespace celray::cli
