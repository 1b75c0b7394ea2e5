#pragma once
// --tile I/N and --crop x0,y0,x1,y1 of `celray render`: one rectangle of the frame, rendered with
// the guard band the renderer needs (celray::renderGuard) so its pixels are the whole frame's bit
// for bit, and written as a tile file that `celray merge` puts back together.
//
// The grid of --tile I/N: R = round(sqrt(N * height / width)) rows (at least 1, at most N), so
// the tiles come out near square in pixels; the N tiles are dealt to the rows in order, the
// first N mod R rows one more than the others (N / R columns); rows split the height, and each
// row's columns its width, at floor(k * size / count). Tiles count from 1, row by row from the
// top left. 16 tiles of a square frame are 4 x 4; 7 of a 4:3 frame are 2 rows of 4 and 3.
#include <string>

#include <CLI/CLI.hpp>

#include <celray/trace.hpp>

namespace celray::cli {

struct TileArguments {
    std::string tile;  // --tile I/N
    std::string crop;  // --crop x0,y0,x1,y1
};

void addTileArguments(CLI::App& command, TileArguments& args);

struct TilePlan {
    bool tiled = false;   // --tile or --crop given
    PixelWindow window;   // the pixels the tile holds, [x0, x1) x [y0, y1)
    int index = 0;        // --tile I/N: I and N; --crop: 0 and 0
    int count = 0;
};

// Whether a tile option was given (checked before the scene is loaded).
bool wantsTile(const TileArguments& args);

// The tile of a width x height frame; throws UsageError naming the option for a malformed value,
// I outside 1..N, a tile count the frame cannot hold, or a crop beyond the frame.
TilePlan planTile(const TileArguments& args, int width, int height);

// The rectangle of tile `index` (1-based) of `count` in a width x height frame (the grid above);
// every tile is non-empty when tileGridFits.
PixelWindow tileWindow(int index, int count, int width, int height);
bool tileGridFits(int count, int width, int height);

}  // namespace celray::cli
