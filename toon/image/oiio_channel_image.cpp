// Multi-channel float images (render passes in one EXR) read through OpenImageIO: part of the image
// module (libcelray_oiio.so) only, like every file that includes OpenImageIO.
#include "toon/image/oiio_channel_image.hpp"

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "toon/image/oiio_bounded_read.hpp"
#include "toon/image/oiio_window.hpp"

namespace celray {

namespace {

std::string reasonOr(const std::string& reason, const char* fallback) { return reason.empty() ? fallback : reason; }

}  // namespace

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
