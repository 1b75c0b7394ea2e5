#pragma once
// What `celray --version` prints: celray's version, then the libraries that decide what an image
// looks like and how fast it comes (a bug report with these names the whole stack).
#include <string>

namespace celray::cli {

// "celray 0.1.0\nEmbree 3.13.5, OpenImageIO 2.4.7, OpenMesh 9.0.0, oneTBB 2021.8, libspng 0.7.3, zlib 1.2.13\n"
// "OpenImageIO 2.4.7 (headers; ...)..." (no final newline): the second line says what is loaded when.
std::string versionText();

}  // namespace celray::cli
