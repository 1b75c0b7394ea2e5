#pragma once
// Private to the image module (libcelray_oiio.so): named float channels from an EXR (celray writes
// them itself: exr_channel_writer.hpp).
#include <string>

#include "toon/image/image_library.hpp"

namespace celray {

std::string readOiioChannels(const std::string& path, ChannelImageRead& image);

}  // namespace celray
