#pragma once
// The image libraries celray runs with, for `celray --version`, without loading OpenImageIO for it.
#include <string>

namespace celray {

// "2.4.7": the headers' version (OIIO_VERSION_STRING) when the image module is not loaded — asking
// the library itself would load its whole dependency tree (toon/image/image_library.hpp) — or the
// loaded library's own, which may be newer.
std::string openImageIOVersion();

// Which of the two openImageIOVersion() gave, and when the library is loaded.
std::string openImageIOVersionNote();

}  // namespace celray
