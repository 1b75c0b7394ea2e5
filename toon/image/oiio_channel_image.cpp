// Multi-channel float images (render passes in one EXR) through OpenImageIO: part of the image
// module (libcelray_oiio.so) only, like every file that includes OpenImageIO.
#include "toon/image/oiio_channel_image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

namespace celray {

namespace {

std::string reasonOr(const std::string& reason, const char* fallback) { return reason.empty() ? fallback : reason; }

// OpenImageIO's EXR writer goes through its own file; the bytes must be on the disk before the
// caller renames the temporary over the target.
std::string syncFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::strerror(errno);
    std::string failure;
    if (::fsync(fd) != 0) failure = std::strerror(errno);
    if (::close(fd) != 0 && failure.empty()) failure = std::strerror(errno);
    return failure;
}

}  // namespace

std::string writeOiioChannels(const std::string& path, const ChannelImageData& image) {
    const std::size_t channels = image.names.size();
    if (channels == 0 || image.planes.size() != channels) return "write failed (no channels to write)";
    // OpenImageIO writes interleaved pixels; the passes arrive one plane per channel. Interleaved a
    // row at a time: a whole interleaved copy would be as large as all the planes, and fresh memory
    // costs a page fault per 4 KiB.
    const std::size_t width = std::size_t(image.width);
    std::vector<float> row(width * channels);

    auto out = OIIO::ImageOutput::create(path);
    if (!out) return "cannot write this image format (" + OIIO::geterror() + ")";
    if (!out->supports("channelformats") && std::string(out->format_name()) != "openexr")
        return "cannot write named channels in this format (use .exr)";
    OIIO::ImageSpec spec(image.width, image.height, int(channels), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.names;
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    for (std::size_t c = 0; c < channels; ++c) {
        if (image.names[c] == "A") spec.alpha_channel = int(c);
        if (image.names[c] == "Z") spec.z_channel = int(c);
    }
    spec.attribute("DateTime", image.dateTime);  // identical input, identical bytes
    for (const auto& [name, value] : image.attributes) spec.attribute(name, value);
    if (!out->open(path, spec)) return "cannot write (" + reasonOr(out->geterror(), "the image library gave no reason") + ")";
    for (int y = 0; y < image.height; ++y) {
        const std::size_t first = std::size_t(y) * width;
        for (std::size_t c = 0; c < channels; ++c)
            for (std::size_t x = 0; x < width; ++x) row[x * channels + c] = image.planes[c][first + x];
        if (!out->write_scanline(y, 0, OIIO::TypeDesc::FLOAT, row.data())) {
            const std::string reason = out->geterror();
            out->close();
            return "write failed (" + reasonOr(reason, "the image library gave no reason") + ")";
        }
    }
    if (!out->close()) return "write failed while closing (" + reasonOr(out->geterror(), "the image library gave no reason") + ")";
    const std::string synced = syncFile(path);
    if (!synced.empty()) return "write failed (" + synced + ")";
    // OpenEXR's writer reports failed writes itself; the header must read back with every channel
    // (reading the pixels back too would double the cost of a file of some 40 planes).
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "write failed (the written file does not read back: " + reasonOr(OIIO::geterror(), "the image library gave no reason") + ")";
    // OpenEXR stores the channels sorted by name, so they read back in that order.
    std::vector<std::string> written = image.names, read = in->spec().channelnames;
    const bool whole = in->spec().width == image.width && in->spec().height == image.height;
    in->close();
    std::sort(written.begin(), written.end());
    std::sort(read.begin(), read.end());
    if (!whole || read != written) return "write failed (the written file does not read back whole)";
    return {};
}

std::string readOiioChannels(const std::string& path, ChannelImageRead& image) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "cannot read image (" + OIIO::geterror() + ")";
    const OIIO::ImageSpec& spec = in->spec();
    image.width = spec.width;
    image.height = spec.height;
    image.names = spec.channelnames;
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height), channels = std::size_t(spec.nchannels);
    std::vector<float> interleaved(pixels * channels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, interleaved.data()))
        return "cannot read image (" + reasonOr(in->geterror(), "the image library gave no reason") + ")";
    in->close();
    image.planes.assign(channels, std::vector<float>(pixels));
    for (std::size_t c = 0; c < channels; ++c)
        for (std::size_t i = 0; i < pixels; ++i) image.planes[c][i] = interleaved[i * channels + c];
    image.attributes.clear();
    for (const OIIO::ParamValue& p : spec.extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING) image.attributes.emplace_back(p.name().string(), p.get_string());
    return {};
}

}  // namespace celray
