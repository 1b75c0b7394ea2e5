#pragma once
// How large an image celray agrees to decode, judged on what its header claims before any pixel is
// allocated. A header is a few bytes that anyone can write: 69 bytes of PNG may claim 60000 x 60000
// pixels, and a reader that believes it allocates (and zero-fills) gigabytes, or runs for minutes,
// before it finds the data missing. Header-only, so the image module (libcelray_oiio.so) links no
// celray code. Private to toon/image.
#include <cstdint>
#include <string>

namespace celray {

// 16384 a side is the largest texture OpenGL implementations commonly take; the count allows any
// shape of that area, the side any strip a 1-D ramp or a panorama could be.
inline constexpr std::uint64_t kMaxImageSide = 65536;
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t(16384) * 16384;

// Deflate (PNG, and zlib everywhere) expands one byte of stream into at most 1032 bytes of data:
// a 258-byte match coded in 2 bits is its densest code.
inline constexpr std::uint64_t kDeflateMaxExpansion = 1032;

// Empty when a width x height image is one celray reads; otherwise why not, phrased to follow
// "<file>: ".
inline std::string claimedSizeProblem(std::int64_t width, std::int64_t height) {
    const std::string claim = std::to_string(width) + " x " + std::to_string(height) + " pixels";
    if (width <= 0 || height <= 0) return "the image header claims " + claim + "; an image has at least one pixel";
    if (std::uint64_t(width) > kMaxImageSide || std::uint64_t(height) > kMaxImageSide ||
        std::uint64_t(width) * std::uint64_t(height) > kMaxImagePixels)
        return "the image header claims " + claim + ", more than celray reads (at most " + std::to_string(kMaxImageSide) +
               " a side and " + std::to_string(kMaxImagePixels) + " pixels)";
    return {};
}

// Empty when `fileBytes` of PNG can hold the deflated rows of a width x height image of
// `bitsPerPixel` (1 when unknown: the least any PNG stores); otherwise why not. Every row is a
// filter byte and its packed samples, so the stream is at least that over kDeflateMaxExpansion
// (an interlaced image stores more rows, never fewer bytes). A claim that fails this is a truncated
// or forged file, refused before its pixels are allocated.
inline std::string pngContentProblem(std::int64_t width, std::int64_t height, int bitsPerPixel, std::uint64_t fileBytes) {
    const std::uint64_t rowBytes = 1 + (std::uint64_t(width) * std::uint64_t(bitsPerPixel) + 7) / 8;
    const std::uint64_t rawBytes = std::uint64_t(height) * rowBytes;
    // The slack covers the zlib and chunk framing a small file spends more of.
    if (rawBytes <= (fileBytes + 64) * kDeflateMaxExpansion) return {};
    return "the PNG header claims " + std::to_string(width) + " x " + std::to_string(height) + " pixels, more than its " +
           std::to_string(fileBytes) + " bytes can hold: the file is truncated or corrupt";
}

}  // namespace celray
