#pragma once
// Private to the image module (libcelray_oiio.so): named float channels to and from an EXR.
#include <string>

#include "toon/image/image_library.hpp"

namespace celray {

std::string writeOiioChannels(const std::string& path, const ChannelImageData& image);
std::string readOiioChannels(const std::string& path, ChannelImageRead& image);

}  // namespace celray
