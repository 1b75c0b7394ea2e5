#include "toon/image/image_library_version.hpp"

// The version header only (it includes nothing and declares no function): the OpenImageIO
// libraries themselves are linked by the image module alone.
#include <OpenImageIO/oiioversion.h>

#include "toon/image/image_library.hpp"

namespace celray {

std::string openImageIOVersion() {
    if (imageLibraryLoaded()) return imageLibrary("OpenImageIO").version();
    return OIIO_VERSION_STRING;
}

std::string openImageIOVersionNote() {
    if (imageLibraryLoaded()) return "OpenImageIO: loaded from " + imageLibraryPath();
    return "OpenImageIO: the headers' version; the library is loaded only to read or write formats other than PNG";
}

}  // namespace celray
