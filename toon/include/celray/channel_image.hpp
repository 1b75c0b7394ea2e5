#pragma once
// A float image of named channels, such as the render passes (AOVs) of one frame in one
// multi-layer OpenEXR file. Channel names follow OpenEXR's convention: "layer.channel" ("N.X",
// "CryptoObject00.R"), a bare name for the default layer ("R", "Z"). Written by celray itself and
// read through the image module (OpenImageIO), atomically like every celray output. The planes hold floats in
// memory whatever the file stores; each channel's format says what the file stores (OpenEXR keeps
// a type per channel), so a pass that needs no 32 bits is written as half.
#include <string>
#include <utility>
#include <vector>

namespace celray {

// Where an image's pixels sit in a larger one, a tile's in its frame: the pixels start at (x, y)
// of a fullWidth x fullHeight image (OpenEXR's data window inside its display window). A
// fullWidth of 0: the pixels are the whole image.
struct ImageWindow {
    int x = 0, y = 0;
    int fullWidth = 0, fullHeight = 0;
    bool whole() const { return fullWidth == 0; }
};

// How a channel is stored in the file: 32-bit float, or 16-bit half (1 sign, 5 exponent, 10
// mantissa bits: integers to 2048 exact, about 3 significant digits).
enum class ChannelFormat { Float, Half };

struct ChannelImage {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;          // one per channel, in file order
    std::vector<std::vector<float>> planes;  // planes[c]: width * height values of names[c], top row first
    std::vector<std::pair<std::string, std::string>> attributes;  // string header attributes
    // One per channel (as read; as written by add()); a channel past its end is Float.
    std::vector<ChannelFormat> formats;
    ImageWindow window;  // as written and read (a tile of a farm render); whole by default

    // The plane of a channel, or null when there is none of that name.
    const std::vector<float>* find(const std::string& name) const;
    // The value of a string attribute, or "" when absent.
    std::string attribute(const std::string& name) const;
    // How channel c is stored in the file.
    ChannelFormat format(std::size_t c) const { return c < formats.size() ? formats[c] : ChannelFormat::Float; }
    std::vector<float>& add(const std::string& name, ChannelFormat format = ChannelFormat::Float);  // a new zero plane
    // A plane made elsewhere, moved in (width * height values); no copy.
    std::vector<float>& add(const std::string& name, std::vector<float>&& plane, ChannelFormat format = ChannelFormat::Float);
};

// Writes an .exr (the only format with named channels here), by celray itself: single-part
// scanlines, ZIP, each channel half or float as its format says. Throws Error("<path>: ...") on
// failure; the target is then untouched.
void writeChannelImage(const ChannelImage& image, const std::string& path);

// Throws Error("<path>: ...") unless `path` can take the passes: named .exr, in a writable folder,
// not a folder itself. Checked before a render, so a bad path does not cost the render first.
void checkWritableChannelImagePath(const std::string& path);

// Reads every channel (as floats, with the format the file stores it in) and string attribute of a
// float image file. Throws Error("<path>: ...").
ChannelImage readChannelImage(const std::string& path);

}  // namespace celray
