#pragma once
// The OpenImageIO celray runs with, for `celray --version` (its headers stay in this folder).
#include <string>

namespace celray {

// "2.4.5", the library's own (openimageio_version()), which may be newer than the headers'.
std::string openImageIOVersion();

}  // namespace celray
