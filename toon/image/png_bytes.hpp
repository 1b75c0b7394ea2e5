#pragma once
// An 8-bit image as PNG bytes in memory, for pictures that are inlined rather than written as files
// (the comparison report's zoomed crops). OpenImageIO stays in this folder.
#include <cstdint>
#include <vector>

#include <celray/image.hpp>

namespace celray {

// Throws Error when OpenImageIO cannot encode it (a size of zero, an unknown channel count).
std::vector<std::uint8_t> encodePng(const Image8& image);

}  // namespace celray
