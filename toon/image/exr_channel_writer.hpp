#pragma once
// Private to the image module: the render passes' multi-channel OpenEXR file, written by celray
// itself, as PNG is. Loading OpenImageIO (some 260 shared libraries) cost a passes run about three
// plain frames of CPU before a single pass was written; a single-part scanline EXR with per-channel
// half or float and ZIP compression is a few hundred bytes of header and zlib, so it needs none of
// it (tracer/bench/README.md, "Render passes"). Reading the passes back stays with OpenImageIO.
//
// What is written (OpenEXR 2 file layout, version 2, single part, scanlines): the required header
// attributes (channels sorted by name, as OpenEXR stores them; compression (ZIP for the passes,
// kPassesCodec); data and display
// window; increasing-y line order; pixel aspect 1; screen window centre 0, width 1), `capDate` from
// the date (OpenImageIO's "DateTime"), then the caller's string attributes sorted by name; the offset table; the
// chunks (of 16 rows for ZIP), each compressed after OpenEXR's byte split and delta predictor
// (any OpenEXR reader decodes them), or stored raw where compression would not make it smaller,
// as OpenEXR's own writer does.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "toon/image/image_library.hpp"

namespace celray {

// Writes `image` to `file` (created or truncated; every write checked, synced before close).
// Throws Error("<target>: ...") naming what is wrong (an empty, duplicated or over-long channel
// name, a failed write). Chunks are compressed in parallel in the caller's task arena, each by one
// thread from its own rows only, so the bytes are the same for any thread count. At most a few
// MiB of chunks are held at a time, whatever the image's size.
// A channel made a row at a time as it is written instead of held as a plane: writes the width
// values of row y (0: the image's top row) to `values`. Called from the writer's threads, for
// each row once, in no fixed order: it reads only what does not change while the file is written.
using ChannelRows = std::function<void(int y, float* values)>;

// How the chunks are compressed: ZIP (16-row chunks, zlib level 1), RLE (one row a chunk,
// OpenEXR's run-length code) or none (one row a chunk); each after OpenEXR's byte split and delta
// predictor but none, each chunk stored raw where the code would not make it smaller.
enum class ExrCodec { Zip, Zips, Rle, None };

// `rows`: empty, or one per name, where a non-empty one stands in for planes[c] (which may then
// be null). The bytes are those of the same values held as planes.
void writeExrChannels(const std::string& target, const std::string& file, const ChannelImageData& image,
                      const std::vector<ChannelRows>& rows = {}, ExrCodec codec = ExrCodec::Zip);

// The codec celray's passes are written with (tracer/bench/README.md, "Render passes", has the
// measurements that chose it).
constexpr ExrCodec kPassesCodec = ExrCodec::Zip;

// writeChannelImage's work for planes and rows alike: checks `path`, dates the header and writes
// the file atomically (nothing is left at `path` when it fails).
void writeChannelImageData(const std::string& path, ChannelImageData& image, const std::vector<ChannelRows>& rows = {},
                           ExrCodec codec = kPassesCodec);

// The 16-bit half nearest `value` (ties to even; overflow to infinity; NaN stays NaN), as
// OpenEXR's half type rounds.
std::uint16_t halfBits(float value);

}  // namespace celray
