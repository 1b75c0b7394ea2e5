#pragma once
// The files of `celray render --tile/--crop`: the tile's rectangle of the colour image and of the
// passes, each recording where it sits and which render it belongs to, for `celray merge`.
//
// The record, one string under the key "celray:tile" (a tEXt chunk in PNG, a string attribute in
// EXR, whose data and display windows also place the tile):
//     render=0123456789abcdef;frame=1920,1080;window=0,0,640,360;tile=1/9;part=image
// render: the render's identity (render_identity.hpp); frame: the full image's size; window:
// x0,y0,x1,y1 of the tile's pixels (x1, y1 exclusive); tile: I/N, or crop; part: image or passes.
// PNG has no header field for a window, and a sidecar file could be lost or mixed up when a farm
// copies outputs around, so the tile carries its record itself, in both formats.
#include <string>

#include <celray/channel_image.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>

#include "tracer/cli/tile_arguments.hpp"

namespace celray::cli {

inline constexpr const char* kTileRecordKey = "celray:tile";

struct TileRecord {
    std::string render;
    int frameWidth = 0, frameHeight = 0;
    PixelWindow window;
    int index = 0, count = 0;  // 0, 0: a crop
    std::string part;          // "image" or "passes"
};

std::string tileRecordText(const TileRecord& record);
// False for text that is not a whole record.
bool parseTileRecord(const std::string& text, TileRecord& record);

// Refuses, before any work, outputs a tile cannot have: a format other than PNG and EXR, --svg.
void checkTileOutputs(const std::string& output, const std::string& svg);

void writeTileImage(const Image& frame, const TilePlan& tile, const std::string& identity, const std::string& path,
                    const ImageEncoding& encoding);
void writeTilePasses(const ChannelImage& frame, const TilePlan& tile, const std::string& identity, const std::string& path);

}  // namespace celray::cli
