#pragma once
// The image library behind the formats celray does not write itself, loaded only when a run needs one.
//
// Why a module: Debian's OpenImageIO is built against OpenCV, FFmpeg, GDAL, DCMTK, poppler and more;
// a program that links it loads some 260 shared libraries (about 0.4 s and 120 MiB) before main().
// So nothing in celray links OpenImageIO. Everything that includes it is built into its own module,
// libcelray_oiio.so (installed beside libcelray), which imageLibrary() opens with dlopen on first use.
// PNG, the common case, never needs it (toon/image/png_codec.hpp). This header includes no
// OpenImageIO and shows no OpenImageIO type: what crosses the boundary is standard C++ only, and a
// failure comes back as a reason string (the caller turns it into celray::Error with the file name).
//
// Giving the module another OpenImageIO function:
//   1. Declare it here as a pure virtual member of ImageLibrary taking and returning standard types
//      (or as a factory for another interface with no OpenImageIO in it, such as
//      `virtual std::unique_ptr<TextureSampler> createTextureSampler(const TextureOptions&) = 0;`
//      with TextureSampler declared in a header of its own in this folder).
//   2. Implement it in the module: toon/image/oiio_image_library.cpp, or an oiio_*.cpp file of its own
//      listed in celray_oiio_module's sources (toon/image/CMakeLists.txt). Only those files include
//      OpenImageIO headers; nothing outside the module links the OpenImageIO libraries.
//   3. Add 1 to the number in CELRAY_IMAGE_LIBRARY_FACTORY. The module's one exported symbol carries
//      it, so a module built from other sources is refused by name instead of being called through
//      the wrong table.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <celray/channel_image.hpp>
#include <celray/material.hpp>

namespace celray {

struct TextureImage;  // texture_sampler.hpp

// The module's factory: extern "C" const ImageLibrary* CELRAY_IMAGE_LIBRARY_FACTORY(), the one symbol
// it exports. The number is the interface's version.
#define CELRAY_IMAGE_LIBRARY_FACTORY celray_image_library_v7
#define CELRAY_IMAGE_LIBRARY_NAME_OF(symbol) #symbol
#define CELRAY_IMAGE_LIBRARY_NAME(symbol) CELRAY_IMAGE_LIBRARY_NAME_OF(symbol)
inline constexpr const char* kImageLibraryFactory = CELRAY_IMAGE_LIBRARY_NAME(CELRAY_IMAGE_LIBRARY_FACTORY);

// What the module is asked to write: `pixels` in memory, `fileChannels` of them per pixel in the
// file, `pixelStride` bytes from one pixel to the next in memory (more than the file's channels
// when the file keeps RGB of RGBA).
struct ImageWriteRequest {
    std::string path;             // the file to create (a temporary; its extension picks the format)
    int width = 0;
    int height = 0;
    int fileChannels = 0;
    bool floatPixels = false;     // float in memory and in the file; otherwise 8-bit unsigned
    const void* pixels = nullptr;
    std::size_t pixelStride = 0;
    std::string dateTime;         // "YYYY:MM:DD HH:MM:SS", recorded by the formats that store one
    // Tag the file as linear light with Rec.709/sRGB primaries (EXR: its chromaticities attribute
    // and OpenImageIO's colour-space name), for a float file written through an ImageEncoding.
    bool linearRec709 = false;
    ImageWindow window;  // where the pixels sit in a larger image (a tile's), recorded by EXR
    std::vector<std::pair<std::string, std::string>> attributes;  // string header attributes (EXR)
};

// A multi-channel float image (a multi-layer EXR of render passes): `planes[c]` holds channel
// `names[c]`, width * height floats, top row first; `attributes` are string header attributes.
// Written by celray itself (exr_channel_writer.hpp), read by the module (readChannels).
struct ChannelImageData {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;
    std::vector<const float*> planes;  // write: one per name; read: unused (see ChannelImageRead)
    std::vector<bool> half;            // one per name: stored as 16-bit half (else 32-bit float)
    std::vector<std::pair<std::string, std::string>> attributes;
    std::string dateTime;  // as ImageWriteRequest::dateTime
    ImageWindow window;
};

struct ChannelImageRead {
    int width = 0;
    int height = 0;
    std::vector<std::string> names;
    std::vector<std::vector<float>> planes;  // one per name
    std::vector<bool> half;                  // one per name: the file stores it as half
    std::vector<std::pair<std::string, std::string>> attributes;  // every string attribute of the header
    ImageWindow window;  // the data window's place in the display window
};

struct ImageRead8 {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<std::uint8_t> pixels;  // top row first, channels interleaved
};

class ImageLibrary {
public:
    virtual ~ImageLibrary() = default;
    // The library's own version ("2.4.7"), which may be newer than the headers celray was built with.
    virtual std::string version() const = 0;
    // Empty when a format writes files with this path's extension, otherwise why not.
    virtual std::string checkWritable(const std::string& path) const = 0;
    // Empty on success; otherwise the reason, phrased to follow "<target>: " ("write failed (...)").
    // Every byte is checked on its way to the disk and synced before the file is closed.
    virtual std::string write(const ImageWriteRequest& request) const = 0;
    // Empty on success (`image` filled, converted to 8 bits per channel); otherwise the reason.
    virtual std::string read8(const std::string& path, ImageRead8& image) const = 0;
    // Reads every channel of a float image (names as the file orders them) and its string attributes.
    virtual std::string readChannels(const std::string& path, ChannelImageRead& image) const = 0;
    // A texture's pixels (for the raster version's upload and the tracer's pyramid): empty on success (`image` filled), otherwise the reason.
    virtual std::string readTextureImage(const TextureRef& texture, TextureImage& image) const = 0;
};

// The module, loaded on first call (thread-safe; it stays loaded). Where it is looked for, in order:
// the file named by CELRAY_IMAGE_MODULE when that is set (only there: tests and packagers point it
// anywhere); beside the program or shared library that holds this code (found with dladdr);
// the library folder relative to a program's folder (bin/../lib); the build tree's module.
// Throws Error("<forPath>: ...") in one line naming the module when it cannot be loaded.
const ImageLibrary& imageLibrary(const std::string& forPath);

// Whether the module has been loaded in this process, and from where ("" when not): for --verbose
// and for the tests that hold start-up free of OpenImageIO.
bool imageLibraryLoaded();
std::string imageLibraryPath();

}  // namespace celray
