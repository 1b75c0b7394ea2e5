#include <celray/image_file.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <unistd.h>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/base/input_file.hpp"
#include "toon/image/float_image_write.hpp"
#include "toon/image/image8_encoding.hpp"
#include "toon/base/paths.hpp"
#include "toon/image/image_library.hpp"
#include "toon/image/png_bytes.hpp"
#include "toon/image/recorded_date_time.hpp"

namespace celray {

namespace fs = std::filesystem;

// The time an image file records (TIFF and EXR store one, and their writers insert the wall clock
// when none is given, so no two runs would write the same bytes): SOURCE_DATE_EPOCH when set (the
// reproducible-builds convention), otherwise the epoch itself. Format: "YYYY:MM:DD HH:MM:SS", UTC.
std::string recordedDateTime() {
    std::time_t seconds = 0;
    if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
        char* end = nullptr;
        errno = 0;
        const long long value = std::strtoll(epoch, &end, 10);
        if (errno == 0 && end != epoch && *end == '\0' && value >= 0 && value <= 253402300799LL) seconds = std::time_t(value);
    }
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &utc);
    return text;
}

namespace {

bool isPng(const std::string& path) { return lowerExtension(path) == ".png"; }

// Everything but PNG goes through the image module (loaded here on first use).
void writeThroughLibrary(const std::string& target, const std::string& temporary, int width, int height, int fileChannels,
                         bool floatPixels, const void* pixels, std::size_t pixelStride, bool linearTag = false,
                         const ImageWindow& window = {}, const ImageText& attributes = {}) {
    ImageWriteRequest request;
    request.path = temporary;
    request.width = width;
    request.height = height;
    request.fileChannels = fileChannels;
    request.floatPixels = floatPixels;
    request.pixels = pixels;
    request.pixelStride = pixelStride;
    request.linearRec709 = linearTag;
    request.dateTime = recordedDateTime();  // identical input, identical bytes
    request.window = window;
    request.attributes = attributes;
    const std::string failure = imageLibrary(target).write(request);
    if (!failure.empty()) throw fileError(target, failure);
}

}  // namespace

bool isFloatFormat(const std::string& path) {
    const std::string ext = lowerExtension(path);
    return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

void checkWritableImagePath(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (ext.empty()) throw fileError(path, "output has no extension; name the format, e.g. .png or .exr");
    if (!isPng(path) && !imageLibrary(path).checkWritable(path).empty())
        throw fileError(path, "no image format writes \"" + ext + "\" (try .png, .exr, .tif, .jpg)");
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) throw fileError(path, "the folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0) throw fileError(path, "the folder " + folder.string() + " is not writable");
    if (fs::is_directory(path, ec)) throw fileError(path, "is a folder, not an image file");
}

void writeImage(const Image& image, const std::string& path) { writeFloatImage(image, path, false); }

void writeImage(const Image& image, const std::string& path, const ImageEncoding& encoding) {
    const bool floatFile = isFloatFormat(path);
    if (!encoding.alpha && encoding.colorSpace == ColorSpace::Raw && !floatFile) {
        writeImage(image, path);  // the seed's bytes
        return;
    }
    if (!floatFile) {
        writeImage(encodeImage8(image, encoding), path);
        return;
    }
    writeFloatImage(floatFileImage(image, encoding), path, true);
}

Image floatFileImage(const Image& image, const ImageEncoding& encoding) {
    Image out(image.width, image.height);
    const bool decode = encoding.colorSpace == ColorSpace::Raw;
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        glm::vec4 c = image.color[i];
        const float a = c.a;
        // The transfer curve applies to straight colour: premultiplied values would bend with alpha.
        glm::vec3 rgb(c);
        if (encoding.alpha) rgb = a > 0.0f ? rgb / a : glm::vec3(0.0f);
        if (decode) rgb = glm::vec3(srgbDecode(rgb.r), srgbDecode(rgb.g), srgbDecode(rgb.b));
        if (encoding.alpha) rgb *= a;  // EXR: associated alpha
        out.color[i] = glm::vec4(rgb, a);
    }
    return out;
}

void writeImage(const Image8& image, const std::string& path) {
    // A float format gets what a render writes there (float RGBA in .exr, alpha 1), not OpenImageIO's
    // conversion of 8-bit data (half-float EXR), so the two back ends' files compare like for like.
    if (isFloatFormat(path)) {
        writeImage(toImage(image), path);
        return;
    }
    if (isPng(path)) {
        const std::vector<std::uint8_t> bytes = encodePng(image);  // before the temporary exists: nothing to remove on failure
        writeAtomically(path, [&](const std::string& temporary) { writeWholeFile(path, temporary, bytes.data(), bytes.size()); });
        return;
    }
    writeAtomically(path, [&](const std::string& temporary) {
        writeThroughLibrary(path, temporary, image.width, image.height, image.channels, false, image.pixels.data(),
                            std::size_t(image.channels));
    });
}

void writeFloatImage(const Image& image, const std::string& path, bool linearTag, const ImageWindow& window, const ImageText& attributes) {
    const std::string ext = lowerExtension(path);
    if (ext == ".hdr") {
        // Radiance HDR holds RGB only, and no negative value (its shared exponent makes one
        // garbage): the colour, with a negative channel written as 0.
        std::vector<float> rgb(image.color.size() * 3);
        for (std::size_t i = 0; i < image.color.size(); ++i)
            for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = std::max(image.color[i][c], 0.0f);
        writeAtomically(path, [&](const std::string& temporary) {
            writeThroughLibrary(path, temporary, image.width, image.height, 3, true, rgb.data(), 3 * sizeof(float), linearTag);
        });
        return;
    }
    if (isFloatFormat(path)) {
        // EXR keeps the alpha (coverage); PFM holds RGB only: the first three floats of each pixel.
        const int channels = ext == ".exr" ? 4 : 3;
        writeAtomically(path, [&](const std::string& temporary) {
            writeThroughLibrary(path, temporary, image.width, image.height, channels, true, image.color.data(), sizeof(glm::vec4),
                                linearTag, ext == ".exr" ? window : ImageWindow{}, ext == ".exr" ? attributes : ImageText{});
        });
        return;
    }
    writeImage(toImage8(image, 3), path);
}

Image8 readImage8(const std::string& path) {
    // Before any reader opens it: a FIFO would block the open, a device such as /dev/zero never ends.
    requireReadableFile(path, "image");
    // PNG bytes by any name go through libspng: OpenImageIO's PNG reader lets libpng print its
    // own "libpng error" line for a damaged file, and allocates the claimed image first.
    if (isPng(path) || startsAsPng(path)) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw fileError(path, std::string("cannot read image (") + std::strerror(errno) + ")");
        const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (in.bad()) throw fileError(path, "cannot read image (a read error part way)");
        std::string reason;
        Image8 image = decodePng(bytes, reason);
        if (!reason.empty()) throw fileError(path, "cannot read image: " + reason);
        return image;
    }
    ImageRead8 read;
    const std::string failure = imageLibrary(path).read8(path, read);
    if (!failure.empty()) throw fileError(path, failure);
    Image8 image;
    image.width = read.width;
    image.height = read.height;
    image.channels = read.channels;
    image.pixels = std::move(read.pixels);
    return image;
}

}  // namespace celray
