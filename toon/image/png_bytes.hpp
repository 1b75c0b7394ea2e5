#pragma once
// PNG through libspng (zlib underneath), without OpenImageIO: PNG is what most runs write, and this
// keeps OpenImageIO's dependency tree out of them (toon/image/image_library.hpp). Also the pictures
// inlined rather than written as files (the comparison report's zoomed crops).
#include <cstdint>
#include <string>
#include <vector>

#include <celray/image.hpp>

namespace celray {

// The settings every PNG is written with, chosen by measurement (tracer/bench/README.md, "Start-up
// and image files"): zlib level 1, no row filter. Throws Error("png: ...") for an image that is not
// whole (a size of zero, 1-4 channels).
std::vector<std::uint8_t> encodePng(const Image8& image);

// Decodes PNG bytes: 8-bit grey, grey+alpha, RGB and RGBA keep their channels; a palette or 16-bit
// image becomes 8-bit RGB (RGBA with transparency). Returns empty pixels and sets `reason` on failure.
Image8 decodePng(const std::vector<std::uint8_t>& bytes, std::string& reason);

// Empty when the PNG bytes decode whole within the size limits (image_limits.hpp); otherwise why
// not (libspng's reason: a short file, a bad checksum...). Holds one row in memory, not the image:
// a check for the files another reader (OpenImageIO's, through libpng) decodes afterwards.
std::string pngDecodeProblem(const std::uint8_t* bytes, std::size_t size);

// Whether the file starts with PNG's signature (whatever its name); false when it cannot be read.
bool startsAsPng(const std::string& path);

// "0.7.3, zlib 1.2.13": the libraries PNG goes through, as loaded.
std::string pngLibraryVersion();

}  // namespace celray
