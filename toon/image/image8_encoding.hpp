#pragma once
// The 8-bit bytes of an encoded write (alpha, the sRGB curve): what writeImage(image, path,
// encoding) stores in a PNG, computed in one pass over the float image instead of a float copy
// and a quantisation after it.
#include <cstdint>

#include <celray/image.hpp>
#include <celray/image_file.hpp>

namespace celray {

// Byte for byte quantizeUnorm8(srgbEncode(linear)), NaN and negatives 0, by a search of the 255
// linear values where that byte steps up (found once, from those same two functions), instead of a
// pow per value.
std::uint8_t srgbByte(float linear);

// The image's bytes as the encoding asks: straight colour (divided by alpha) with an alpha channel
// when encoding.alpha, the sRGB curve applied to the straight colour for ColorSpace::Srgb. Rows in
// parallel; every byte depends on its pixel alone, so the result is the same for any thread count.
Image8 encodeImage8(const Image& image, const ImageEncoding& encoding);

}  // namespace celray
