#pragma once
// Cryptomatte (the open ID-matte standard, specification 1.1.0 by Psyop): each name is hashed with
// MurmurHash3_x86_32 (seed 0), the hash becomes a float id by a bit copy with the exponent clamped
// to [1, 254] (no zero, denormal, inf or NaN ids), and every pixel stores the ids that cover it,
// ranked by coverage, two (id, coverage) pairs per RGBA layer: <type>00.R = id of rank 0,
// <type>00.G = its coverage, <type>00.B/A = rank 1, <type>01 = ranks 2 and 3, and so on. The header
// holds, per type, under a key of 7 hex digits of the type name's hash: cryptomatte/<key>/name,
// hash = "MurmurHash3_32", conversion = "uint32_to_float32" and a JSON manifest {name: hex id}.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <celray/channel_image.hpp>
#include <celray/image_output.hpp>

namespace celray {

std::uint32_t murmurHash3_x86_32(std::string_view bytes, std::uint32_t seed = 0);

// The float id of a name's hash (the "uint32_to_float32" conversion).
float cryptomatteId(std::uint32_t hash);
inline float cryptomatteId(std::string_view name) { return cryptomatteId(murmurHash3_x86_32(name)); }
// The manifest's spelling of an id: its float's bits as 8 lower-case hex digits.
std::string cryptomatteHex(float id);
// The metadata key of a Cryptomatte type: the first 7 hex digits of its name's hash.
std::string cryptomatteKey(const std::string& typeName);
// {"name":"hexid",...}, names sorted, JSON-escaped.
std::string cryptomatteManifest(const std::vector<std::string>& names);

constexpr std::uint32_t kNoCryptomatteName = 0xffffffffu;

// What every sample of a frame saw, for the ranking. Sample (sx, sy) of pixel p (samples x samples
// per pixel, stratified) is at keys[p * samples^2 + sy * samples + sx]; its name is
// nameOfKey[key] (the identity when nameOfKey is null: the key is the index into the names), and
// kNoCryptomatteName is the background. A table instead of a plane of names, so the object layer
// reads the hit objects as the render stored them, with no copy per sample.
struct CryptomatteSamples {
    int width = 0, height = 0;  // pixels
    int samples = 1;            // per axis
    const std::uint32_t* keys = nullptr;
    const std::uint32_t* nameOfKey = nullptr;
};

// Adds the layers <typeName>00 ... and the header attributes to `image` (of the samples' size):
// as many layers as the frame's pixels need ranks (ceil(r / 2) for the most names r any pixel
// ranks, at most levels / 2, levels even; at least one layer), since a reader takes a rank no
// layer holds for an empty one. Returns the number of layers. The layers' channels are 32-bit
// float in the file: ids are float bit patterns, and the specification stores the layers whole.
// A pixel's coverage of a name is the weight the colour image's reconstruction filter gives the samples that saw it, over the filter's whole weight there:
// with the pixel box (filter null, the default) each of the pixel's own samples weighs 1/s^2;
// with the taps of a wider filter (filterTaps(), the 1-D weights of the separable filter) every
// sample of the footprint weighs taps_x * taps_y, as the colour image weighs it, normalised over
// the samples inside the image, so a pixel's coverages and its background's sum to 1 and a matte's
// edge is as soft as the colour image's alpha. The background takes part in the weight but is
// never ranked. Ties in coverage rank the smaller id bits first. Rows are ranked in parallel (in
// the caller's task arena), each pixel by one thread in a fixed order: the layers depend on
// nothing but the samples.
int addCryptomatte(ChannelImage& image, const std::string& typeName, const std::vector<std::string>& names,
                   const CryptomatteSamples& samples, const FilterTaps* filter, int levels = 6);

// One rank of one pixel past rank 0 (only where names meet).
struct CryptomatteRank {
    std::size_t pixel;
    std::uint32_t rank;
    float id, coverage;
};

// A type's ranking, before it is made planes: rank 0 of every pixel as two planes (0 where no name
// covers it), the ranks past it per row, the number of layers and the header attributes. So the
// render passes write every layer past the first half from the rows (row()) with no plane of its
// own; addCryptomatte(image, ranks) makes the planes addCryptomatte() adds.
struct CryptomatteRanks {
    std::string typeName;
    int width = 0, height = 0, layers = 1;
    std::vector<float> id, coverage;                 // rank 0, per pixel
    std::vector<std::vector<CryptomatteRank>> rows;  // per row: its pixels' ranks past 0
    std::vector<std::pair<std::string, std::string>> attributes;

    std::size_t channels() const { return std::size_t(layers) * 4; }
    std::string channelName(std::size_t channel) const;  // <typeName>00.R, ...: layer channel / 4, "RGBA"[channel % 4]
    void row(std::size_t channel, int y, float* out) const;  // the width values of that channel's row y
};

// The ranking addCryptomatte does, as ranks (in the caller's task arena, rows in parallel).
CryptomatteRanks rankCryptomatte(const std::string& typeName, const std::vector<std::string>& names, const CryptomatteSamples& samples,
                                 const FilterTaps* filter, int levels = 6);
// Adds the ranks' layers and attributes to `image` (of their size) as addCryptomatte does.
void addCryptomatte(ChannelImage& image, CryptomatteRanks&& ranks);

}  // namespace celray
