// celray merge TILES... -o OUT: the tiles of one render (celray render --tile/--crop) put back
// together into the frame, byte for byte the file the untiled render writes.
#include "tracer/cli/commands.hpp"

#include <cctype>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <celray/channel_image.hpp>
#include <celray/error.hpp>
#include <celray/image_file.hpp>
#include <celray/image_tile_file.hpp>

#include "toon/base/paths.hpp"
#include "tracer/cli/command_support.hpp"
#include "tracer/cli/render_tile_output.hpp"
#include "tracer/cli/usage_error.hpp"

namespace celray::cli {

namespace {

struct MergeArguments {
    std::vector<std::string> tiles;
    std::string output;
};

// One tile as read: its record and its pixels, as stored.
struct Tile {
    TileRecord record;
    bool exr = false;
    StoredImage image;     // part "image"
    ChannelImage passes;   // part "passes"
};

std::string sizeText(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

std::string windowText(const PixelWindow& w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," + std::to_string(w.y1);
}

// The passes' attributes as the render wrote them: without the tile's record, and without what
// OpenImageIO's EXR reader reports of the header that celray's writer sets itself.
std::vector<std::pair<std::string, std::string>> renderAttributes(const std::vector<std::pair<std::string, std::string>>& read) {
    static const char* const writers[] = {kTileRecordKey, "DateTime", "compression", "oiio:ColorSpace", "openexr:lineOrder", "Software"};
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& attribute : read) {
        bool own = false;
        for (const char* name : writers) own |= attribute.first == name;
        if (!own && attribute.first.rfind("oiio:", 0) != 0 && attribute.first.rfind("openexr:", 0) != 0) out.push_back(attribute);
    }
    return out;
}

// A Cryptomatte layer's channel ("CryptoObject01.G"). How many layers a frame has follows the
// most names any of its pixels ranks, so a tile may hold fewer than the frame: the merged frame
// has every layer some tile has (a tile without one has no pixel of that rank: zeros there).
bool isCryptomatteLayer(const std::string& name) {
    const std::size_t dot = name.rfind('.');
    return name.rfind("Crypto", 0) == 0 && dot != std::string::npos && dot >= 2 && std::isdigit((unsigned char)name[dot - 1]) &&
           std::isdigit((unsigned char)name[dot - 2]);
}

// What every tile of one render's passes has alike: each channel but the layers with its format,
// and the layers' types.
std::set<std::string> channelSignature(const ChannelImage& passes) {
    std::set<std::string> out;
    for (std::size_t c = 0; c < passes.names.size(); ++c) {
        const std::string& name = passes.names[c];
        if (isCryptomatteLayer(name))
            out.insert("layer " + name.substr(0, name.rfind('.') - 2));
        else
            out.insert(name + (passes.format(c) == ChannelFormat::Half ? " half" : " float"));
    }
    return out;
}

Tile readTile(const std::string& path) {
    Tile tile;
    std::string record;
    tile.exr = lowerExtension(path) == ".exr";
    if (tile.exr) {
        ChannelImage channels = readChannelImage(path);
        record = channels.attribute(kTileRecordKey);
        if (record.empty()) throw Error(path + ": is not a celray tile (no " + kTileRecordKey + " record: render it with --tile or --crop)");
        if (!parseTileRecord(record, tile.record)) throw Error(path + ": its " + kTileRecordKey + " record is damaged: " + record);
        // A tile that is the whole frame (--tile 1/1) has its data window equal to its display window.
        const ImageWindow w = channels.window.whole() ? ImageWindow{0, 0, channels.width, channels.height} : channels.window;
        if (w.x != tile.record.window.x0 || w.y != tile.record.window.y0 || w.fullWidth != tile.record.frameWidth ||
            w.fullHeight != tile.record.frameHeight)
            throw Error(path + ": its EXR data and display windows disagree with its tile record (" + windowText(tile.record.window) + ")");
        if (tile.record.part == "image")
            tile.image = storedImageOf(channels, path);
        else
            tile.passes = std::move(channels);
    } else {
        tile.image = readStoredImage(path);
        for (const auto& [key, value] : tile.image.text)
            if (key == kTileRecordKey) record = value;
        if (record.empty()) throw Error(path + ": is not a celray tile (no " + kTileRecordKey + " record: render it with --tile or --crop)");
        if (!parseTileRecord(record, tile.record)) throw Error(path + ": its " + kTileRecordKey + " record is damaged: " + record);
        if (tile.record.part != "image") throw Error(path + ": its record names render passes, which are EXR; the file is PNG");
    }
    const int width = tile.record.part == "image" ? tile.image.width() : tile.passes.width;
    const int height = tile.record.part == "image" ? tile.image.height() : tile.passes.height;
    if (width != tile.record.window.width() || height != tile.record.window.height())
        throw Error(path + ": holds " + sizeText(width, height) + " pixels, but its record places " +
                    sizeText(tile.record.window.width(), tile.record.window.height()) + " (" + windowText(tile.record.window) + ")");
    return tile;
}

// Empty when `tile` belongs with `first` (same render, frame, part, format and channels).
std::string mismatch(const Tile& tile, const Tile& first, const std::string& firstPath) {
    const TileRecord &a = tile.record, &b = first.record;
    if (a.render != b.render) return "is a tile of another render (render " + a.render + "; " + firstPath + " is of render " + b.render + ")";
    if (a.frameWidth != b.frameWidth || a.frameHeight != b.frameHeight)
        return "is a tile of a " + sizeText(a.frameWidth, a.frameHeight) + " frame; " + firstPath + "'s frame is " + sizeText(b.frameWidth, b.frameHeight);
    if (a.part != b.part) return "holds the " + std::string(a.part == "image" ? "image" : "render passes") + "; " + firstPath + " holds the " + b.part;
    if (tile.exr != first.exr) return std::string("is ") + (tile.exr ? "EXR" : "PNG") + "; " + firstPath + " is " + (first.exr ? "EXR" : "PNG");
    if (a.count > 0 && b.count > 0 && a.count != b.count) return "is tile " + std::to_string(a.index) + "/" + std::to_string(a.count) + "; " + firstPath + " is of a grid of " + std::to_string(b.count);
    if (a.part == "image") {
        if (!tile.exr && tile.image.pixels8.channels != first.image.pixels8.channels) return "has another channel count than " + firstPath;
        if (tile.exr && tile.image.linearTag != first.image.linearTag) return "is tagged in another colour space than " + firstPath;
        return {};
    }
    if (channelSignature(tile.passes) != channelSignature(first.passes)) return "has other channels than " + firstPath;
    if (renderAttributes(tile.passes.attributes) != renderAttributes(first.passes.attributes)) return "has other header attributes than " + firstPath;
    return {};
}

int runMerge(const MergeArguments& args) {
    checkWritableImagePath(args.output);
    for (const std::string& tile : args.tiles)
        if (samePath(tile, args.output)) throw UsageError("-o " + args.output + ": is one of the tiles; merge into a file of its own");
    Tile first = readTile(args.tiles.front());
    Tile reference;  // the first tile's record, format and channels, without its pixels
    reference.record = first.record;
    reference.exr = first.exr;
    reference.image.linearTag = first.image.linearTag;
    reference.image.pixels8.channels = first.image.pixels8.channels;
    reference.passes.names = first.passes.names;
    reference.passes.formats = first.passes.formats;
    reference.passes.attributes = first.passes.attributes;
    const TileRecord& frame = reference.record;
    const bool passes = frame.part == "passes";
    if (first.exr != (lowerExtension(args.output) == ".exr"))
        throw Error(args.output + ": the tiles are " + (first.exr ? "EXR" : "PNG") + "; name the merged file ." + (first.exr ? "exr" : "png"));
    const std::size_t pixels = std::size_t(frame.frameWidth) * std::size_t(frame.frameHeight);
    std::vector<int> owner(pixels, -1);  // which tile each pixel came from: overlaps and gaps

    StoredImage image;
    // The passes by channel name, in OpenEXR's order (sorted by name, as they read back).
    std::map<std::string, std::pair<ChannelFormat, std::vector<float>>> planes;
    if (!passes) {
        image.floatPixels = first.exr;
        image.linearTag = first.image.linearTag;
        if (first.exr)
            image.color = Image(frame.frameWidth, frame.frameHeight);
        else {
            image.pixels8.width = frame.frameWidth;
            image.pixels8.height = frame.frameHeight;
            image.pixels8.channels = first.image.pixels8.channels;
            image.pixels8.pixels.assign(pixels * std::size_t(image.pixels8.channels), 0);
        }
    }
    std::vector<bool> seenIndex(std::size_t(frame.count) + 1, false);
    for (std::size_t t = 0; t < args.tiles.size(); ++t) {
        const std::string& path = args.tiles[t];
        Tile tile = t == 0 ? std::move(first) : readTile(path);
        const std::string wrong = mismatch(tile, reference, args.tiles.front());
        if (!wrong.empty()) throw Error(path + ": " + wrong);
        const PixelWindow& w = tile.record.window;
        if (tile.record.count > 0) seenIndex[std::size_t(tile.record.index)] = true;
        const std::size_t width = std::size_t(w.width());
        for (int y = w.y0; y < w.y1; ++y) {
            const std::size_t row = std::size_t(y) * std::size_t(frame.frameWidth);
            for (int x = w.x0; x < w.x1; ++x) {
                int& o = owner[row + std::size_t(x)];
                if (o >= 0)
                    throw Error(path + ": overlaps " + args.tiles[std::size_t(o)] + " (both hold pixel " + std::to_string(x) + "," + std::to_string(y) + ")");
                o = int(t);
            }
            const std::size_t from = std::size_t(y - w.y0) * width, to = row + std::size_t(w.x0);
            if (passes) {
                for (std::size_t c = 0; c < tile.passes.names.size(); ++c) {
                    auto& [format, plane] = planes[tile.passes.names[c]];
                    if (plane.empty()) format = tile.passes.format(c), plane.assign(pixels, 0.0f);
                    std::copy_n(tile.passes.planes[c].begin() + std::ptrdiff_t(from), width, plane.begin() + std::ptrdiff_t(to));
                }
            } else if (image.floatPixels) {
                std::copy_n(tile.image.color.color.begin() + std::ptrdiff_t(from), width, image.color.color.begin() + std::ptrdiff_t(to));
            } else {
                const std::size_t n = std::size_t(image.pixels8.channels);
                std::copy_n(tile.image.pixels8.pixels.begin() + std::ptrdiff_t(from * n), width * n,
                            image.pixels8.pixels.begin() + std::ptrdiff_t(to * n));
            }
        }
    }
    for (std::size_t i = 0; i < pixels; ++i) {
        if (owner[i] >= 0) continue;
        const int x = int(i % std::size_t(frame.frameWidth)), y = int(i / std::size_t(frame.frameWidth));
        // Tiles of an I/N grid: the gap is the tile not given that holds the pixel.
        for (int index = 1; index <= frame.count; ++index) {
            const PixelWindow w = tileWindow(index, frame.count, frame.frameWidth, frame.frameHeight);
            if (!seenIndex[std::size_t(index)] && x >= w.x0 && x < w.x1 && y >= w.y0 && y < w.y1)
                throw Error(args.output + ": tile " + std::to_string(index) + "/" + std::to_string(frame.count) + " (pixels " + windowText(w) +
                            ") is missing");
        }
        throw Error(args.output + ": the tiles leave a gap: pixel " + std::to_string(i % std::size_t(frame.frameWidth)) + "," +
                        std::to_string(i / std::size_t(frame.frameWidth)) + " of the " + sizeText(frame.frameWidth, frame.frameHeight) +
                        " frame is in none of them");
    }
    if (passes) {
        ChannelImage merged;
        merged.width = frame.frameWidth;
        merged.height = frame.frameHeight;
        merged.attributes = renderAttributes(reference.passes.attributes);
        for (auto& [name, plane] : planes) merged.add(name, std::move(plane.second), plane.first);
        writeChannelImage(merged, args.output);
    } else {
        writeStoredImage(image, args.output);
    }
    return 0;
}

}  // namespace

void addMergeCommand(CLI::App& app, int& exitCode) {
    auto args = std::make_shared<MergeArguments>();
    CLI::App* command = app.add_subcommand("merge", "join the tiles of one render (render --tile/--crop) into the frame, byte for byte the untiled file");
    command->add_option("tiles", args->tiles, "the tile files (.png or .exr), every tile of the frame once, in any order")->required();
    command->add_option("-o,--output", args->output, "the merged frame (.png for PNG tiles, .exr for EXR tiles and passes)")->required();
    command->callback([args, &exitCode] { exitCode = runMerge(*args); });
}

}  // namespace celray::cli
