#pragma once
// PNG through libspng (zlib underneath), without OpenImageIO: PNG is what most runs write, and this
// keeps OpenImageIO's dependency tree out of them (toon/image/image_library.hpp). Also the pictures
// inlined rather than written as files (the comparison report's zoomed crops).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <celray/image.hpp>

namespace celray {

// The settings every PNG is written with, chosen by measurement (tracer/bench/README.md, "Start-up
// and image files"): zlib level 1, no row filter. Throws Error("png: ...") for an image that is not
// whole (a size of zero, 1-4 channels).
std::vector<std::uint8_t> encodePng(const Image8& image);

// The same with tEXt chunks (keyword, Latin-1 text; keywords of 1-79 characters), before the pixels.
std::vector<std::uint8_t> encodePng(const Image8& image, const std::vector<std::pair<std::string, std::string>>& text);

// The tEXt, zTXt and iTXt chunks of PNG bytes, keyword and text; empty when there are none or the
// bytes do not decode.
std::vector<std::pair<std::string, std::string>> pngText(const std::vector<std::uint8_t>& bytes);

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
