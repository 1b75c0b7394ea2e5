#include "toon/image/png_bytes.hpp"

#include <cstdlib>
#include <memory>

#include <spng.h>
#include <zlib.h>

#include <celray/error.hpp>

namespace celray {

namespace {

// Measured on a 1920x1080 render of scenes/default.json (tracer/bench/README.md, "Start-up and image
// files"): zlib's fastest level without a row filter writes the frame in about a third of the time
// of OpenImageIO's defaults (level 6, adaptive filters) for a file about 1.6x the size; the flat
// bands of a toon image compress well without a filter, and every filter or higher level costs more
// time than it saves in bytes.
constexpr int kCompressionLevel = 1;
constexpr int kFilterChoice = SPNG_FILTER_CHOICE_NONE;

struct ContextFree {
    void operator()(spng_ctx* context) const { spng_ctx_free(context); }
};
using Context = std::unique_ptr<spng_ctx, ContextFree>;

std::uint8_t colourType(int channels) {
    switch (channels) {
        case 1: return SPNG_COLOR_TYPE_GRAYSCALE;
        case 2: return SPNG_COLOR_TYPE_GRAYSCALE_ALPHA;
        case 3: return SPNG_COLOR_TYPE_TRUECOLOR;
        default: return SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    }
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image8& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * std::size_t(image.channels))
        throw Error("png: not a whole 8-bit image");
    Context context(spng_ctx_new(SPNG_CTX_ENCODER));
    if (!context) throw Error("png: out of memory");
    spng_ihdr header{};
    header.width = std::uint32_t(image.width);
    header.height = std::uint32_t(image.height);
    header.bit_depth = 8;
    header.color_type = colourType(image.channels);
    int error = spng_set_option(context.get(), SPNG_ENCODE_TO_BUFFER, 1);
    if (!error) error = spng_set_ihdr(context.get(), &header);
    if (!error) error = spng_set_option(context.get(), SPNG_IMG_COMPRESSION_LEVEL, kCompressionLevel);
    if (!error) error = spng_set_option(context.get(), SPNG_FILTER_CHOICE, kFilterChoice);
    if (!error) error = spng_encode_image(context.get(), image.pixels.data(), image.pixels.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    if (error) throw Error(std::string("png: encoding failed (") + spng_strerror(error) + ")");
    std::size_t size = 0;
    void* buffer = spng_get_png_buffer(context.get(), &size, &error);
    if (!buffer) throw Error(std::string("png: encoding failed (") + spng_strerror(error) + ")");
    const std::unique_ptr<void, decltype(&std::free)> owned(buffer, &std::free);  // ours to free (spng.h)
    const auto* bytes = static_cast<const std::uint8_t*>(buffer);
    return std::vector<std::uint8_t>(bytes, bytes + size);
}

Image8 decodePng(const std::vector<std::uint8_t>& bytes, std::string& reason) {
    Image8 image;
    Context context(spng_ctx_new(0));
    if (!context) {
        reason = "out of memory";
        return image;
    }
    spng_ihdr header{};
    int error = spng_set_png_buffer(context.get(), bytes.data(), bytes.size());
    if (!error) error = spng_get_ihdr(context.get(), &header);
    if (error) {
        reason = spng_strerror(error);
        return image;
    }
    int format = SPNG_FMT_PNG;  // 8-bit grey, grey+alpha, RGB, RGBA: as stored
    int channels = header.color_type == SPNG_COLOR_TYPE_GRAYSCALE         ? 1
                   : header.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                   : header.color_type == SPNG_COLOR_TYPE_TRUECOLOR       ? 3
                                                                          : 4;
    if (header.bit_depth != 8 || header.color_type == SPNG_COLOR_TYPE_INDEXED) {
        spng_trns transparency{};
        const bool alpha = header.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ||
                           header.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ||
                           spng_get_trns(context.get(), &transparency) == 0;
        format = alpha ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
        channels = alpha ? 4 : 3;
    }
    std::size_t size = 0;
    error = spng_decoded_image_size(context.get(), format, &size);
    if (!error) {
        image.pixels.resize(size);
        error = spng_decode_image(context.get(), image.pixels.data(), size, format, format == SPNG_FMT_RGBA8 ? SPNG_DECODE_TRNS : 0);
    }
    if (error) {
        reason = spng_strerror(error);
        image.pixels.clear();
        return image;
    }
    image.width = int(header.width);
    image.height = int(header.height);
    image.channels = channels;
    return image;
}

std::string pngLibraryVersion() { return std::string(spng_version_string()) + ", zlib " + zlibVersion(); }

}  // namespace celray
