#include "toon/image/png_bytes.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>

#include <spng.h>
#include <zlib.h>

#include <celray/error.hpp>
#include "toon/image/image_limits.hpp"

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

std::vector<std::uint8_t> encodePng(const Image8& image) { return encodePng(image, {}); }

std::vector<std::uint8_t> encodePng(const Image8& image, const std::vector<std::pair<std::string, std::string>>& text) {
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
    std::vector<spng_text> chunks(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto& [keyword, value] = text[i];
        if (keyword.empty() || keyword.size() >= sizeof chunks[i].keyword) throw Error("png: a text keyword of 1-79 characters");
        std::memcpy(chunks[i].keyword, keyword.c_str(), keyword.size() + 1);
        chunks[i].type = SPNG_TEXT;
        chunks[i].length = value.size();
        chunks[i].text = const_cast<char*>(value.c_str());  // libspng copies it and never writes it
    }
    if (!error && !chunks.empty()) error = spng_set_text(context.get(), chunks.data(), std::uint32_t(chunks.size()));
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
    if (!error) error = spng_set_image_limits(context.get(), std::uint32_t(kMaxImageSide), std::uint32_t(kMaxImageSide));
    if (!error) error = spng_get_ihdr(context.get(), &header);
    if (error) {
        reason = std::string("the PNG file is truncated or corrupt (") + spng_strerror(error) + ")";
        return image;
    }
    // The claim is checked before the pixels are allocated (and zero-filled): a header may claim
    // far more than the file holds.
    const int storedChannels = header.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                               : header.color_type == SPNG_COLOR_TYPE_TRUECOLOR     ? 3
                               : header.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ? 4
                                                                                      : 1;  // grey, palette index
    reason = claimedSizeProblem(header.width, header.height);
    if (reason.empty()) reason = pngContentProblem(header.width, header.height, storedChannels * header.bit_depth, bytes.size());
    if (!reason.empty()) return image;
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
    const int flags = format == SPNG_FMT_RGBA8 ? SPNG_DECODE_TRNS : 0;
    if (!error && header.interlace_method == SPNG_INTERLACE_NONE) {
        // Row by row into a buffer that grows with them: a file that ends early fails with the
        // memory its real rows took, not the claimed image's zero-filled.
        const std::size_t rowSize = size / header.height;
        error = spng_decode_image(context.get(), nullptr, 0, format, flags | SPNG_DECODE_PROGRESSIVE);
        for (std::size_t y = 0; !error && y < header.height; ++y) {
            image.pixels.resize((y + 1) * rowSize);
            error = spng_decode_row(context.get(), image.pixels.data() + y * rowSize, rowSize);
        }
        if (error == SPNG_EOI) error = 0;
    } else if (!error) {
        // Interlaced: the passes revisit every row, so the image is allocated whole (within the
        // bound pngContentProblem set on it).
        image.pixels.resize(size);
        error = spng_decode_image(context.get(), image.pixels.data(), size, format, flags);
    }
    if (error) {
        reason = std::string("the PNG file is truncated or corrupt (") + spng_strerror(error) + ")";
        image.pixels.clear();
        return image;
    }
    image.width = int(header.width);
    image.height = int(header.height);
    image.channels = channels;
    return image;
}

std::vector<std::pair<std::string, std::string>> pngText(const std::vector<std::uint8_t>& bytes) {
    std::vector<std::pair<std::string, std::string>> out;
    Context context(spng_ctx_new(0));
    if (!context) return out;
    spng_ihdr header{};
    int error = spng_set_png_buffer(context.get(), bytes.data(), bytes.size());
    if (!error) error = spng_set_image_limits(context.get(), std::uint32_t(kMaxImageSide), std::uint32_t(kMaxImageSide));
    if (!error) error = spng_get_ihdr(context.get(), &header);
    // The chunks before the pixels are read with the header; ours are written there.
    std::uint32_t count = 0;
    if (error || spng_get_text(context.get(), nullptr, &count) != 0 || count == 0) return out;
    std::vector<spng_text> chunks(count);
    if (spng_get_text(context.get(), chunks.data(), &count) != 0) return out;
    for (std::uint32_t i = 0; i < count; ++i) out.emplace_back(chunks[i].keyword, std::string(chunks[i].text, chunks[i].length));
    return out;
}

std::string pngDecodeProblem(const std::uint8_t* bytes, std::size_t size) {
    Context context(spng_ctx_new(0));
    if (!context) return "out of memory";
    spng_ihdr header{};
    int error = spng_set_png_buffer(context.get(), bytes, size);
    if (!error) error = spng_set_image_limits(context.get(), std::uint32_t(kMaxImageSide), std::uint32_t(kMaxImageSide));
    if (!error) error = spng_get_ihdr(context.get(), &header);
    auto damaged = [](int code) { return std::string("the PNG file is truncated or corrupt (") + spng_strerror(code) + ")"; };
    if (error) return damaged(error);
    if (std::string problem = claimedSizeProblem(header.width, header.height); !problem.empty()) return problem;
    if (std::string problem = pngContentProblem(header.width, header.height, 1, size); !problem.empty()) return problem;
    // Row by row into one row's buffer: every byte inflated and every check made, in one row's memory.
    std::vector<std::uint8_t> row(std::size_t(header.width) * 8);
    error = spng_decode_image(context.get(), nullptr, 0, SPNG_FMT_PNG, SPNG_DECODE_PROGRESSIVE);  // as stored: no conversion
    while (!error) error = spng_decode_row(context.get(), row.data(), row.size());
    return error == SPNG_EOI ? std::string() : damaged(error);
}

bool startsAsPng(const std::string& path) {
    char head[8] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(head, sizeof head);
    return in.gcount() == 8 && std::memcmp(head, "\x89PNG\r\n\x1a\n", 8) == 0;
}

std::string pngLibraryVersion() { return std::string(spng_version_string()) + ", zlib " + zlibVersion(); }

}  // namespace celray
