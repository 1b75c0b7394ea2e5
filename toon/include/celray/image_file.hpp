#pragma once
// Image files: PNG through libspng, every other format through OpenImageIO, which is loaded only
// when a run reads or writes one (its own module, libcelray_oiio.so, installed beside libcelray;
// without it those formats fail with one line naming it, and PNG still works). Every write goes to a temporary file in the target folder that
// is renamed over the target only once it is complete, so a failed or interrupted write leaves the
// previous file untouched and no partial file behind.
#include <string>

#include <celray/image.hpp>

namespace celray {

// True for the formats written as float (.exr, .hdr, .pfm): they keep the unclamped linear values,
// .exr as RGBA (alpha: coverage, 1 for an 8-bit image), .hdr and .pfm as RGB (they hold no alpha;
// .hdr holds no negative value either, so one is written as 0).
// Every other format (.png, .tif, .jpg, ...) is written as 8-bit clamped, rounded values.
bool isFloatFormat(const std::string& path);

// Starts loading, on a background thread, what reading or writing `path` needs (OpenImageIO's
// module for any format but PNG), and returns at once; the read or write then finds it loaded.
// Optional: without it the first read or write loads it.
void prepareImageFile(const std::string& path);

// Checks the extension names a format celray can write and the folder exists and is writable,
// before any work. Throws Error("<path>: ..."). After prepareImageFile(path), a format the image
// module always writes (.exr, .hdr, .pfm, .tif, .tiff, .jpg, .jpeg, .bmp, .tga) is accepted without
// waiting for the module; a module that then fails to load fails the write, in the same one line.
void checkWritableImagePath(const std::string& path);

// Throws Error("<path>: ...") on failure; the target is then untouched.
void writeImage(const Image& image, const std::string& path);
void writeImage(const Image8& image, const std::string& path);

// Reads a PNG, or any image OpenImageIO reads, converted to 8 bits per channel.
Image8 readImage8(const std::string& path);

}  // namespace celray
