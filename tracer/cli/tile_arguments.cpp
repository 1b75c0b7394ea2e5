#include "tracer/cli/tile_arguments.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

namespace {

constexpr int kMaxTiles = 1000000;

// A whole decimal number of at most 9 digits (no sign, no space): the options' integers.
bool parseCount(const std::string& text, int& value) {
    if (text.empty() || text.size() > 9) return false;
    for (const char c : text)
        if (c < '0' || c > '9') return false;
    value = std::atoi(text.c_str());
    return true;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t at = text.find(separator, start);
        parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return parts;
        start = at + 1;
    }
}

int rowsFor(int count, int width, int height) {
    const double rows = std::round(std::sqrt(double(count) * double(height) / double(width)));
    return int(std::clamp(rows, 1.0, double(count)));
}

}  // namespace

void addTileArguments(CLI::App& command, TileArguments& args) {
    command.add_option("--tile", args.tile,
                       "render tile I of a near-square grid of N tiles (1-based, row by row from the top left) to a tile file "
                       "that `celray merge` joins; the tile's pixels equal the whole frame's bit for bit");
    command.add_option("--crop", args.crop,
                       "render only the pixels x0..x1-1, y0..y1-1 (top left origin) to a tile file, with the same guarantee as --tile");
}

bool wantsTile(const TileArguments& args) { return !args.tile.empty() || !args.crop.empty(); }

bool tileGridFits(int count, int width, int height) {
    const int rows = rowsFor(count, width, height);
    const int columns = count / rows + (count % rows != 0 ? 1 : 0);
    return rows <= height && columns <= width;
}

PixelWindow tileWindow(int index, int count, int width, int height) {
    const int rows = rowsFor(count, width, height);
    const int base = count / rows, extra = count % rows;
    int first = 0;  // the 0-based index of the row's first tile
    for (int row = 0; row < rows; ++row) {
        const int columns = base + (row < extra ? 1 : 0);
        if (index - 1 < first + columns) {
            const int column = index - 1 - first;
            auto at = [](long long k, long long size, long long parts) { return int(k * size / parts); };
            return PixelWindow{at(column, width, columns), at(row, height, rows), at(column + 1, width, columns), at(row + 1, height, rows)};
        }
        first += columns;
    }
    return {};
}

TilePlan planTile(const TileArguments& args, int width, int height) {
    TilePlan plan;
    if (!wantsTile(args)) return plan;
    if (!args.tile.empty() && !args.crop.empty()) throw UsageError("--tile and --crop: give one of them");
    plan.tiled = true;
    if (!args.tile.empty()) {
        const std::string what = "--tile " + args.tile;
        const std::vector<std::string> parts = split(args.tile, '/');
        if (parts.size() != 2 || !parseCount(parts[0], plan.index) || !parseCount(parts[1], plan.count))
            throw UsageError(what + ": expected I/N, tile I of N (whole numbers, e.g. 3/16)");
        if (plan.count < 1 || plan.count > kMaxTiles) throw UsageError(what + ": the tile count N must be 1.." + std::to_string(kMaxTiles));
        if (plan.index < 1 || plan.index > plan.count)
            throw UsageError(what + ": the tile I must be 1.." + std::to_string(plan.count) + " (tiles count from 1)");
        if (!tileGridFits(plan.count, width, height))
            throw UsageError(what + ": a " + std::to_string(width) + "x" + std::to_string(height) + " frame cannot be cut into " +
                             std::to_string(plan.count) + " tiles");
        plan.window = tileWindow(plan.index, plan.count, width, height);
        return plan;
    }
    const std::string what = "--crop " + args.crop;
    const std::vector<std::string> parts = split(args.crop, ',');
    int v[4] = {};
    if (parts.size() != 4 || !parseCount(parts[0], v[0]) || !parseCount(parts[1], v[1]) || !parseCount(parts[2], v[2]) ||
        !parseCount(parts[3], v[3]))
        throw UsageError(what + ": expected x0,y0,x1,y1, whole pixel numbers (x1, y1 exclusive), e.g. 0,0,640,360");
    if (v[2] <= v[0] || v[3] <= v[1]) throw UsageError(what + ": the rectangle is empty (x1 must exceed x0, y1 y0)");
    if (v[2] > width || v[3] > height)
        throw UsageError(what + ": reaches beyond the " + std::to_string(width) + "x" + std::to_string(height) + " frame");
    plan.window = PixelWindow{v[0], v[1], v[2], v[3]};
    return plan;
}

}  // namespace celray::cli
