#include <celray/channel_image.hpp>

#include <filesystem>

#include <unistd.h>

#include <celray/error.hpp>
#include "toon/base/atomic_file.hpp"
#include "toon/base/fresh_memory.hpp"
#include "toon/base/input_file.hpp"
#include "toon/base/paths.hpp"
#include "toon/image/exr_channel_writer.hpp"
#include "toon/image/image_library.hpp"
#include "toon/image/png_bytes.hpp"
#include "toon/image/recorded_date_time.hpp"

namespace celray {

const std::vector<float>* ChannelImage::find(const std::string& name) const {
    for (std::size_t c = 0; c < names.size(); ++c)
        if (names[c] == name) return &planes[c];
    return nullptr;
}

std::string ChannelImage::attribute(const std::string& name) const {
    for (const auto& [key, value] : attributes)
        if (key == name) return value;
    return {};
}

std::vector<float>& ChannelImage::add(const std::string& name, ChannelFormat format) {
    std::vector<float> plane;
    allocatePlane(plane, std::size_t(width) * std::size_t(height));
    return add(name, std::move(plane), format);
}

std::vector<float>& ChannelImage::add(const std::string& name, std::vector<float>&& plane, ChannelFormat format) {
    formats.resize(names.size(), ChannelFormat::Float);  // channels pushed without add() are Float
    formats.push_back(format);
    names.push_back(name);
    planes.push_back(std::move(plane));
    return planes.back();
}

void checkWritableChannelImagePath(const std::string& path) {
    if (lowerExtension(path) != ".exr") throw fileError(path, "render passes are written as one multi-layer OpenEXR file: name it .exr");
    std::filesystem::path folder = std::filesystem::path(path).parent_path();
    if (folder.empty()) folder = ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) throw fileError(path, "the folder " + folder.string() + " does not exist");
    if (::access(folder.c_str(), W_OK) != 0) throw fileError(path, "the folder " + folder.string() + " is not writable");
    if (std::filesystem::is_directory(path, ec)) throw fileError(path, "is a folder, not an image file");
}

void writeChannelImage(const ChannelImage& image, const std::string& path) {
    checkWritableChannelImagePath(path);
    ChannelImageData data;
    data.width = image.width;
    data.height = image.height;
    data.names = image.names;
    for (std::size_t c = 0; c < image.planes.size(); ++c) {
        if (image.planes[c].size() != std::size_t(image.width) * std::size_t(image.height))
            throw fileError(path, "write failed (channel \"" + image.names[c] + "\" does not hold width x height values)");
        data.planes.push_back(image.planes[c].data());
        data.half.push_back(image.format(c) == ChannelFormat::Half);
    }
    data.attributes = image.attributes;
    data.window = image.window;  // a tile's place in its frame: the EXR's data window
    writeChannelImageData(path, data);
}

void writeChannelImageData(const std::string& path, ChannelImageData& image, const std::vector<ChannelRows>& rows, ExrCodec codec) {
    checkWritableChannelImagePath(path);
    image.dateTime = recordedDateTime();
    // Written by celray itself (exr_channel_writer.hpp says why): no OpenImageIO to load.
    writeAtomically(path, [&](const std::string& temporary) { writeExrChannels(path, temporary, image, rows, codec); });
}

ChannelImage readChannelImage(const std::string& path) {
    requireReadableFile(path, "image");  // before the reader opens it (a FIFO, /dev/zero)
    if (startsAsPng(path)) {
        // Checked through libspng first, as textures are: libpng, under OpenImageIO, prints its
        // own line for a damaged file.
        const std::string bytes = readTextFile(path, "image");
        const std::string problem = pngDecodeProblem(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        if (!problem.empty()) throw fileError(path, "cannot read image: " + problem);
    }
    ChannelImageRead read;
    const std::string failure = imageLibrary(path).readChannels(path, read);
    if (!failure.empty()) throw fileError(path, failure);
    ChannelImage image;
    image.width = read.width;
    image.height = read.height;
    image.names = std::move(read.names);
    image.planes = std::move(read.planes);
    for (const bool half : read.half) image.formats.push_back(half ? ChannelFormat::Half : ChannelFormat::Float);
    image.attributes = std::move(read.attributes);
    image.window = read.window;
    return image;
}

}  // namespace celray
