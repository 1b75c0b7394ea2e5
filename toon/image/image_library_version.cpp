#include "toon/image/image_library_version.hpp"

#include <OpenImageIO/imageio.h>

namespace celray {

std::string openImageIOVersion() {
    const int v = OIIO::openimageio_version();  // 10000 * major + 100 * minor + patch
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

}  // namespace celray
