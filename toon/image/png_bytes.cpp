#include "toon/image/png_bytes.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <celray/error.hpp>

namespace celray {

std::vector<std::uint8_t> encodePng(const Image8& image) {
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives `out`, which writes through it
    auto out = OIIO::ImageOutput::create("png");
    if (!out || !out->supports("ioproxy")) throw Error("png: OpenImageIO cannot encode PNG in memory (" + OIIO::geterror() + ")");
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        throw Error("png: not a whole 8-bit image");
    out->set_ioproxy(&memory);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    if (image.channels == 4) spec.alpha_channel = 3;
    if (!out->open("memory.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close())
        throw Error("png: encoding failed (" + out->geterror() + ")");
    return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace celray
