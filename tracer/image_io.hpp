#pragma once
// Image files through OpenImageIO. Every write goes to a temporary file in the target folder that
// is renamed over the target only once it is complete, so a failed or interrupted write leaves the
// previous file untouched and no partial file behind.
#include <cstdint>
#include <string>
#include <vector>

#include "tracer/framebuffer.hpp"

namespace celray {

// An 8-bit image as an RGBA8 framebuffer holds it, top row first.
struct Image8 {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> pixels;

    std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

// Clamps and rounds the framebuffer's linear colour exactly as glReadPixels of an RGBA8 target.
Image8 toImage8(const Framebuffer& framebuffer, int channels = 3);

// True for formats that keep float values (EXR, HDR, and TIFF/EXR variants written as float).
bool isFloatFormat(const std::string& path);

// Checks the extension names a format OpenImageIO can write and the folder exists, before any work.
// Throws Error("<path>: ...").
void checkWritableImagePath(const std::string& path);

// 8-bit formats get clamped, rounded values; float formats keep the unclamped linear values.
// Throws Error("<path>: ...") on failure; the target is then untouched.
void writeImage(const std::string& path, const Framebuffer& framebuffer);
void writeImage(const std::string& path, const Image8& image);

// Reads any image OpenImageIO reads, converted to 8 bits per channel.
Image8 readImage8(const std::string& path);

// Atomic write of a text file (reports).
void writeTextFile(const std::string& path, const std::string& text);

// Removes the temporary files of writes in progress. Async-signal-safe: an interrupt handler calls
// it before _exit() so that an interrupted write leaves nothing behind (the target itself is only
// ever replaced by rename, so it is untouched).
void removeTemporaryFilesNow();

}  // namespace celray
