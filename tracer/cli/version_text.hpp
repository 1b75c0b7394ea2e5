#pragma once
// What `celray --version` prints: celray's version, then the libraries that decide what an image
// looks like and how fast it comes (a bug report with these names the whole stack).
#include <string>

namespace celray::cli {

// "celray 0.4.0\nEmbree 3.13.5, OpenImageIO 2.4.5, OpenMesh 9.0.0, oneTBB 2021.8.0" (no final newline).
std::string versionText();

}  // namespace celray::cli
