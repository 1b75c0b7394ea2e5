#pragma once
// Inside the image module: a tile's place in its frame (ImageWindow) as OpenEXR's data window
// inside its display window, through OpenImageIO's spec.
#include <OpenImageIO/imageio.h>

#include <celray/channel_image.hpp>

namespace celray {

inline void setWindow(OIIO::ImageSpec& spec, const ImageWindow& window) {
    if (window.whole()) return;  // the spec's defaults: the data window is the display window
    spec.x = window.x;
    spec.y = window.y;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = window.fullWidth;
    spec.full_height = window.fullHeight;
}

inline ImageWindow readWindow(const OIIO::ImageSpec& spec) {
    ImageWindow window;
    if (spec.x == spec.full_x && spec.y == spec.full_y && spec.width == spec.full_width && spec.height == spec.full_height) return window;
    // Relative to the display window's corner, which is (0, 0) in celray's own files.
    window.x = spec.x - spec.full_x;
    window.y = spec.y - spec.full_y;
    window.fullWidth = spec.full_width;
    window.fullHeight = spec.full_height;
    return window;
}

}  // namespace celray
