#pragma once
// The version of the celray a program runs against (the library's, not the headers' it was built with).
namespace celray {

const char* version();  // "MAJOR.MINOR.PATCH"

}  // namespace celray
