// Multi-channel float images (render passes in one EXR) through OpenImageIO: part of the image
// module (libcelray_oiio.so) only, like every file that includes OpenImageIO.
#include "toon/image/oiio_channel_image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>

#include <fcntl.h>
#include <unistd.h>

#include <OpenImageIO/half.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/parallel.h>

#include "toon/image/oiio_bounded_read.hpp"
#include "toon/image/oiio_window.hpp"

namespace celray {

namespace {

std::string reasonOr(const std::string& reason, const char* fallback) { return reason.empty() ? fallback : reason; }

bool isHalf(const ChannelImageData& image, std::size_t c) { return c < image.half.size() && image.half[c]; }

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
    // OpenImageIO writes interleaved pixels in the file's own per-channel types; the passes arrive
    // one float plane per channel. Interleaved and converted (half where asked) a block of rows at a
    // time into one buffer: a whole interleaved copy would be as large as all the planes (fresh
    // memory costs a page fault per 4 KiB), and a row at a time would hand OpenEXR one chunk at a
    // time, which it can only compress serially. A block of whole chunks, under the 16 MiB
    // OpenImageIO splits larger writes at, lets its thread pool compress them side by side.
    const std::size_t width = std::size_t(image.width);
    std::vector<std::size_t> offset(channels);
    std::size_t pixelBytes = 0;
    for (std::size_t c = 0; c < channels; ++c) {
        offset[c] = pixelBytes;
        pixelBytes += isHalf(image, c) ? sizeof(Imath::half) : sizeof(float);
    }
    const std::size_t rowBytes = width * pixelBytes;
    const int blockRows = std::max<int>(32, int((std::size_t(16) << 20) / rowBytes) / 32 * 32);
    std::vector<unsigned char> block(rowBytes * std::size_t(std::min(blockRows, image.height)));

    auto out = OIIO::ImageOutput::create(path);
    if (!out) return "cannot write this image format (" + OIIO::geterror() + ")";
    if (!out->supports("channelformats") && std::string(out->format_name()) != "openexr")
        return "cannot write named channels in this format (use .exr)";
    OIIO::ImageSpec spec(image.width, image.height, int(channels), OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.names;
    for (std::size_t c = 0; c < channels; ++c) spec.channelformats.push_back(isHalf(image, c) ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = -1;
    spec.z_channel = -1;
    for (std::size_t c = 0; c < channels; ++c) {
        if (image.names[c] == "A") spec.alpha_channel = int(c);
        if (image.names[c] == "Z") spec.z_channel = int(c);
    }
    spec.attribute("DateTime", image.dateTime);  // identical input, identical bytes
    // ZIP, as every OpenEXR reader and Cryptomatte expect (lossless, 16-row blocks), at zlib level
    // 1: deflating some 40 float planes is most of the cost of the file, and level 1 takes about a
    // third less time than the default level for a file about a tenth larger
    // (tracer/bench/README.md, "Render passes"). The level is the writer's alone; readers see plain ZIP.
    spec.attribute("compression", "zip:1");
    for (const auto& [name, value] : image.attributes) spec.attribute(name, value);
    setWindow(spec, image.window);
    if (!out->open(path, spec)) return "cannot write (" + reasonOr(out->geterror(), "the image library gave no reason") + ")";
    for (int y = 0; y < image.height; y += blockRows) {
        const int rows = std::min(blockRows, image.height - y);
        const std::size_t first = std::size_t(y) * width;
        // Rows side by side on OpenImageIO's pool (each writes only its own bytes).
        OIIO::parallel_for(int64_t(0), int64_t(rows), [&](int64_t row) {
            unsigned char* pixels = block.data() + std::size_t(row) * rowBytes;
            const std::size_t begin = first + std::size_t(row) * width;
            for (std::size_t c = 0; c < channels; ++c) {
                const float* plane = image.planes[c] + begin;
                unsigned char* to = pixels + offset[c];
                if (isHalf(image, c)) {
                    for (std::size_t i = 0; i < width; ++i, to += pixelBytes) {
                        const Imath::half h(plane[i]);
                        std::memcpy(to, &h, sizeof h);
                    }
                } else {
                    for (std::size_t i = 0; i < width; ++i, to += pixelBytes) std::memcpy(to, plane + i, sizeof(float));
                }
            }
        });
        if (!out->write_scanlines(spec.y + y, spec.y + y + rows, 0, OIIO::TypeDesc::UNKNOWN, block.data(), OIIO::stride_t(pixelBytes))) {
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
    if (!in) {
        const std::string reason = OIIO::geterror();  // geterror() clears it
        return "cannot read image (" + reasonOr(reason.substr(0, reason.find('\n')), "not an image OpenImageIO reads") + ")";
    }
    std::error_code ec;
    const std::string claim = claimProblem(*in, std::filesystem::file_size(path, ec));
    if (!claim.empty()) return "cannot read image: " + claim;
    const OIIO::ImageSpec& spec = in->spec();
    image.width = spec.width;
    image.height = spec.height;
    image.names = spec.channelnames;
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height), channels = std::size_t(spec.nchannels);
    std::vector<float> interleaved;
    const std::string failure = readPixelsGrowing(*in, interleaved);
    if (!failure.empty()) return "cannot read image (" + failure + ")";
    image.half.clear();
    for (std::size_t c = 0; c < channels; ++c) image.half.push_back(spec.channelformat(int(c)) == OIIO::TypeDesc::HALF);
    in->close();
    image.planes.assign(channels, std::vector<float>(pixels));
    for (std::size_t c = 0; c < channels; ++c)
        for (std::size_t i = 0; i < pixels; ++i) image.planes[c][i] = interleaved[i * channels + c];
    image.window = readWindow(spec);
    image.attributes.clear();
    for (const OIIO::ParamValue& p : spec.extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING) image.attributes.emplace_back(p.name().string(), p.get_string());
    return {};
}

}  // namespace celray
