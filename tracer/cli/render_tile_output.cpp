#include "tracer/cli/render_tile_output.hpp"

#include <cstdio>

#include <celray/image_tile_file.hpp>

#include "tracer/cli/usage_error.hpp"
#include "toon/base/paths.hpp"

namespace celray::cli {

namespace {

TileRecord recordOf(const TilePlan& tile, const std::string& identity, int width, int height, const char* part) {
    TileRecord record;
    record.render = identity;
    record.frameWidth = width;
    record.frameHeight = height;
    record.window = tile.window;
    record.index = tile.index;
    record.count = tile.count;
    record.part = part;
    return record;
}

}  // namespace

std::string tileRecordText(const TileRecord& r) {
    const PixelWindow& w = r.window;
    const std::string which = r.count > 0 ? std::to_string(r.index) + "/" + std::to_string(r.count) : "crop";
    return "render=" + r.render + ";frame=" + std::to_string(r.frameWidth) + "," + std::to_string(r.frameHeight) + ";window=" +
           std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," + std::to_string(w.y1) + ";tile=" + which +
           ";part=" + r.part;
}

bool parseTileRecord(const std::string& text, TileRecord& r) {
    char render[64] = {}, rest[64] = {};
    int consumed = 0;
    PixelWindow& w = r.window;
    if (std::sscanf(text.c_str(), "render=%63[0-9a-f];frame=%d,%d;window=%d,%d,%d,%d;tile=%n", render, &r.frameWidth, &r.frameHeight,
                    &w.x0, &w.y0, &w.x1, &w.y1, &consumed) != 7 || consumed == 0)
        return false;
    r.render = render;
    const std::string tail = text.substr(std::size_t(consumed));
    if (tail.rfind("crop;", 0) == 0) {
        r.index = r.count = 0;
        if (std::sscanf(tail.c_str(), "crop;part=%63s", rest) != 1) return false;
    } else if (std::sscanf(tail.c_str(), "%d/%d;part=%63s", &r.index, &r.count, rest) != 3) {
        return false;
    }
    r.part = rest;
    if (r.part != "image" && r.part != "passes") return false;
    return r.frameWidth > 0 && r.frameHeight > 0 && w.x0 >= 0 && w.y0 >= 0 && w.x1 > w.x0 && w.y1 > w.y0 && w.x1 <= r.frameWidth &&
           w.y1 <= r.frameHeight;
}

void checkTileOutputs(const std::string& output, const std::string& svg) {
    if (!holdsTiles(output)) throw UsageError("-o " + output + ": a tile is written as .png or .exr (the formats that record its place)");
    if (!svg.empty()) throw UsageError("--svg " + svg + ": the strokes are the whole frame's; render them without --tile or --crop");
}

void writeTileImage(const Image& frame, const TilePlan& tile, const std::string& identity, const std::string& path,
                    const ImageEncoding& encoding) {
    const PixelWindow& w = tile.window;
    const std::string record = tileRecordText(recordOf(tile, identity, frame.width, frame.height, "image"));
    writeImageTile(frame, w.x0, w.y0, w.width(), w.height(), path, encoding, {{kTileRecordKey, record}});
}

void writeTilePasses(const ChannelImage& frame, const TilePlan& tile, const std::string& identity, const std::string& path) {
    const PixelWindow& w = tile.window;
    ChannelImage out;
    out.width = w.width();
    out.height = w.height();
    out.names = frame.names;
    out.formats = frame.formats;
    out.attributes = frame.attributes;
    out.attributes.emplace_back(kTileRecordKey, tileRecordText(recordOf(tile, identity, frame.width, frame.height, "passes")));
    out.window = ImageWindow{w.x0, w.y0, frame.width, frame.height};
    for (const std::vector<float>& plane : frame.planes) {
        std::vector<float> cropped(std::size_t(out.width) * std::size_t(out.height));
        for (int y = 0; y < out.height; ++y)
            for (int x = 0; x < out.width; ++x)
                cropped[std::size_t(y) * std::size_t(out.width) + std::size_t(x)] =
                    plane[std::size_t(w.y0 + y) * std::size_t(frame.width) + std::size_t(w.x0 + x)];
        out.planes.push_back(std::move(cropped));
    }
    writeChannelImage(out, path);
}

}  // namespace celray::cli
