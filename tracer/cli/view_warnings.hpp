#pragma once
// Warnings from what the camera sees, after a render or a raster frame, for an image that came out
// black or empty for a reason the user can fix: a mesh seen mostly from behind its faces (wound
// inward, so the seed shader draws it black), nothing in view, or an edge-on view where every
// visible point is outline. Each is a full line "<file>: <what>" for printWarnings.
#include <string>
#include <vector>

#include <celray/image.hpp>
#include <celray/scene.hpp>
#include <celray/trace.hpp>

namespace celray::cli {

// `image` is what was written. "Nothing in view" needs it to show no geometry as well as the coarse
// grid of rays to see none (the grid could miss a small or thin object the image shows): the
// traced image, whose alpha is coverage, or a raster frame, opaque, where a pixel shows geometry if
// it differs from the background (which black outline on a black background does not).
std::vector<std::string> viewWarnings(const Scene& scene, const TraceScene& traced, const Image& image);
std::vector<std::string> viewWarnings(const Scene& scene, const TraceScene& traced, const Image8& raster);

}  // namespace celray::cli
