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
#include <vector>

#include <celray/channel_image.hpp>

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

// Adds the layers <typeName>00 ... (levels / 2 of them, levels even) and the header attributes to
// `image`. sampleNames[p * samplesPerPixel + k] is the index into `names` of what sample k of pixel
// p saw, or kNoCryptomatteName for the background (it takes part in the pixel's weight, so edges
// get fractional coverage, but is never ranked). Every sample weighs the same (the box filter of
// the colour image); ties in coverage rank the smaller id bits first, so the layers depend on
// nothing but the samples.
void addCryptomatte(ChannelImage& image, const std::string& typeName, const std::vector<std::string>& names,
                    const std::vector<std::uint32_t>& sampleNames, int samplesPerPixel, int levels = 6);

}  // namespace celray
