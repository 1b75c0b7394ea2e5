#pragma once
// Private to the image module: the one writer of float colour images, shared by writeImage and
// the tile files (image_tile_file.hpp), so a merged frame goes through the very code an untiled
// render's does and gets its bytes.
#include <string>
#include <utility>
#include <vector>

#include <celray/channel_image.hpp>
#include <celray/image.hpp>
#include <celray/image_file.hpp>

namespace celray {

using ImageText = std::vector<std::pair<std::string, std::string>>;

// Every float format as computed, and the 8-bit ones through toImage8; linearTag:
// ImageWriteRequest::linearRec709. An .exr also records `window` and the string `attributes`.
void writeFloatImage(const Image& image, const std::string& path, bool linearTag, const ImageWindow& window = {},
                     const ImageText& attributes = {});

// The values a float file stores for a render written with `encoding` (writeImage's): linear,
// premultiplied by alpha.
Image floatFileImage(const Image& image, const ImageEncoding& encoding);

}  // namespace celray
