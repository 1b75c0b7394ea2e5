#pragma once
// Every input celray reads is a regular file that it can open. Checked with stat() before any
// open(): opening a FIFO blocks until something writes to it, and a device such as /dev/zero
// never ends, so neither may reach a reader.
#include <string>

namespace celray {

// Throws Error("<path>: <what>") for a missing or unreadable path, a folder, or anything that is
// not a regular file. `kind` names the file in messages ("mesh", "scene").
void requireReadableFile(const std::string& path, const char* kind);

// The whole file, after requireReadableFile. Throws Error("<path>: ...") as it does, or for a read
// error part way.
std::string readTextFile(const std::string& path, const char* kind);

}  // namespace celray
