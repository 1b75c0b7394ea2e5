#include <celray/image_tile_file.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/base/input_file.hpp"
#include "toon/base/paths.hpp"
#include "toon/image/float_image_write.hpp"
#include "toon/image/image8_encoding.hpp"
#include "toon/image/png_bytes.hpp"

namespace celray {

namespace {

bool isPngPath(const std::string& path) { return lowerExtension(path) == ".png"; }
bool isExrPath(const std::string& path) { return lowerExtension(path) == ".exr"; }

Image crop(const Image& frame, int x, int y, int width, int height) {
    Image out(width, height);
    for (int row = 0; row < height; ++row)
        for (int column = 0; column < width; ++column)
            out.color[std::size_t(row) * std::size_t(width) + std::size_t(column)] =
                frame.color[std::size_t(y + row) * std::size_t(frame.width) + std::size_t(x + column)];
    return out;
}

void writePng(const Image8& pixels, const ImageTextRecords& text, const std::string& path) {
    const std::vector<std::uint8_t> bytes = encodePng(pixels, text);
    writeAtomically(path, [&](const std::string& temporary) { writeWholeFile(path, temporary, bytes.data(), bytes.size()); });
}

}  // namespace

bool holdsTiles(const std::string& path) { return isPngPath(path) || isExrPath(path); }

void writeImageTile(const Image& frame, int x, int y, int width, int height, const std::string& path, const ImageEncoding& encoding,
                    const ImageTextRecords& text) {
    if (!holdsTiles(path)) throw fileError(path, "tiles are written as .png or .exr");
    if (x < 0 || y < 0 || width <= 0 || height <= 0 || x + width > frame.width || y + height > frame.height)
        throw fileError(path, "the tile does not lie within the frame");
    const Image tile = crop(frame, x, y, width, height);
    if (isPngPath(path)) {
        // writeImage's two 8-bit paths: the seed's bytes (RGB) for the default encoding, else
        // encodeImage8 (alpha, sRGB). Both act on each pixel alone, so a crop's bytes are the frame's.
        const bool plain = !encoding.alpha && encoding.colorSpace == ColorSpace::Raw;
        writePng(plain ? toImage8(tile, 3) : encodeImage8(tile, encoding), text, path);
        return;
    }
    ImageWindow window;
    window.x = x;
    window.y = y;
    window.fullWidth = frame.width;
    window.fullHeight = frame.height;
    writeFloatImage(floatFileImage(tile, encoding), path, true, window, text);
}

StoredImage readStoredImage(const std::string& path) {
    StoredImage image;
    if (startsAsPng(path)) {
        requireReadableFile(path, "image");
        std::ifstream in(path, std::ios::binary);
        if (!in) throw fileError(path, std::string("cannot read image (") + std::strerror(errno) + ")");
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (in.bad()) throw fileError(path, "cannot read image (a read error part way)");
        std::string reason;
        image.pixels8 = decodePng(bytes, reason);
        if (!reason.empty()) throw fileError(path, "cannot read image: " + reason);
        image.text = pngText(bytes);
        return image;
    }
    return storedImageOf(readChannelImage(path), path);  // one line naming the file when it is no image
}

StoredImage storedImageOf(const ChannelImage& channels, const std::string& path) {
    StoredImage image;
    const char* names[4] = {"R", "G", "B", "A"};
    const std::vector<float>* planes[4];
    for (int c = 0; c < 4; ++c) {
        planes[c] = channels.find(names[c]);
        if (!planes[c]) throw fileError(path, std::string("is not a celray frame or tile (no channel ") + names[c] + ")");
    }
    image.floatPixels = true;
    image.color = Image(channels.width, channels.height);
    for (std::size_t i = 0; i < image.color.color.size(); ++i)
        image.color.color[i] = glm::vec4((*planes[0])[i], (*planes[1])[i], (*planes[2])[i], (*planes[3])[i]);
    image.window = channels.window;
    image.linearTag = channels.attribute("oiio:ColorSpace") == "Linear";
    image.text = channels.attributes;
    return image;
}

void writeStoredImage(const StoredImage& image, const std::string& path) {
    if (image.floatPixels != isExrPath(path) || !holdsTiles(path))
        throw fileError(path, image.floatPixels ? "the tiles are EXR; name the output .exr" : "the tiles are PNG; name the output .png");
    if (image.floatPixels)
        writeFloatImage(image.color, path, image.linearTag);
    else
        writeImage(image.pixels8, path);  // the path an untiled 8-bit render's pixels take
}

}  // namespace celray
