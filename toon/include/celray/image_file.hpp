#pragma once
// Image files: PNG through libspng, every other format through OpenImageIO, which is loaded only
// when a run reads or writes one (its own module, libcelray_oiio.so, installed beside libcelray;
// without it those formats fail with one line naming it, and PNG still works). Every write goes to a temporary file in the target folder that
// is renamed over the target only once it is complete, so a failed or interrupted write leaves the
// previous file untouched and no partial file behind.
#include <string>

#include <celray/image.hpp>
#include <celray/image_output.hpp>

namespace celray {

// True for the formats written as float (.exr, .hdr, .pfm): they keep the unclamped linear values,
// .exr as RGBA (alpha: coverage, 1 for an 8-bit image), .hdr and .pfm as RGB (they hold no alpha;
// .hdr holds no negative value either, so one is written as 0).
// Every other format (.png, .tif, .jpg, ...) is written as 8-bit clamped, rounded values.
bool isFloatFormat(const std::string& path);

// Checks the extension names a format celray can write and the folder exists and is writable,
// before any work. Throws Error("<path>: ...").
void checkWritableImagePath(const std::string& path);

// Throws Error("<path>: ...") on failure; the target is then untouched.
void writeImage(const Image& image, const std::string& path);
void writeImage(const Image8& image, const std::string& path);

// How a command writes a render (scenes/README.md, "image"): alpha and the colour space.
struct ImageEncoding {
    // The image's colour is premultiplied by its alpha (coverage over a transparent background):
    // PNG and other 8-bit files get straight (unassociated) colour and an alpha channel, EXR keeps
    // it premultiplied (associated), as each format expects.
    bool alpha = false;
    // raw: 8-bit files get the values as computed; float files get them decoded to linear light
    // with the sRGB curve, since those values are what the 8-bit image shows. srgb: the values are
    // linear light; 8-bit files get them sRGB-encoded, float files as computed. Either way an EXR
    // is linear, tagged with Rec.709/sRGB primaries, and a colour-managed viewer shows it like the PNG.
    ColorSpace colorSpace = ColorSpace::Raw;
};

// writeImage(image, path) when the encoding is the default and the format 8-bit: the seed's bytes.
void writeImage(const Image& image, const std::string& path, const ImageEncoding& encoding);

// The sRGB transfer curve (IEC 61966-2-1), extended to values beyond [0, 1] by odd symmetry and the
// same power law, so the unclamped values of a float output survive a round trip.
float srgbEncode(float linear);
float srgbDecode(float encoded);

// Reads a PNG, or any image OpenImageIO reads, converted to 8 bits per channel.
Image8 readImage8(const std::string& path);

}  // namespace celray
