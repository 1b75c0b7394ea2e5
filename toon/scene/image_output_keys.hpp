#pragma once
// The image block's output keys: "alpha", "colorSpace" and "filter" {"type", "width"}
// (celray/image_output.hpp, scenes/README.md). Strict like the rest of the file.
#include <celray/scene.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// Reads the keys present into `image`; the caller's rejectUnknownKeys lists them. Throws through
// ObjectReader::fail ("<file>: image.filter.width: ...").
void readImageOutput(const ObjectReader& r, ImageSettings& image);

}  // namespace celray
