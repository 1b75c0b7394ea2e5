#pragma once
// Tiles of a frame as files (celray render --tile, celray merge): each holds the pixels of its
// rectangle exactly as the whole frame's file would hold them (8-bit PNG values, EXR floats after
// the encoding), so assembling them and writing the result through the same writer gives the
// untiled file byte for byte. Where a tile sits: EXR records it in its own header (the data
// window inside the display window); PNG has no such field, so the caller's text records
// (tEXt chunks, string attributes in EXR) carry it there. Only .png and .exr hold tiles.
#include <string>
#include <utility>
#include <vector>

#include <celray/channel_image.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>

namespace celray {

using ImageTextRecords = std::vector<std::pair<std::string, std::string>>;

// A tile or a whole frame as its file stores it.
struct StoredImage {
    bool floatPixels = false;  // .exr: `color` (RGBA floats as written); .png: `pixels8`
    Image color;
    Image8 pixels8;
    bool linearTag = false;    // the EXR is tagged linear Rec.709 (writeImage with an encoding)
    ImageWindow window;        // EXR's data window; a PNG reads as whole
    ImageTextRecords text;     // tEXt chunks of a PNG, string attributes of an EXR
    int width() const { return floatPixels ? color.width : pixels8.width; }
    int height() const { return floatPixels ? color.height : pixels8.height; }
};

// Whether tiles of this output can be written (.png or .exr).
bool holdsTiles(const std::string& path);

// The width x height pixels at (x, y) of `frame` as writeImage(frame, path, encoding) would store
// them, placed at (x, y) of the frame (EXR) and with `text` recorded. Atomic; throws Error.
void writeImageTile(const Image& frame, int x, int y, int width, int height, const std::string& path, const ImageEncoding& encoding,
                    const ImageTextRecords& text);

// Reads a .png or .exr as stored (above). Throws Error("<path>: ...").
StoredImage readStoredImage(const std::string& path);

// The colour image an EXR's channels hold (R, G, B, A), as readStoredImage reads it. Throws
// Error("<path>: ...") when a channel is missing.
StoredImage storedImageOf(const ChannelImage& channels, const std::string& path);

// Writes pixels as stored, with no text and the window whole: the bytes writeImage wrote for the
// frame these pixels came from. Atomic; throws Error.
void writeStoredImage(const StoredImage& image, const std::string& path);

}  // namespace celray
