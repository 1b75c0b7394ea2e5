#pragma once
// Private to toon/scene: the image block's "aovs", the render passes a scene asks for, read
// strictly like the rest.
#include <string>
#include <vector>

#include "toon/scene/object_reader.hpp"

namespace celray {

// `r` is the image block; its "aovs" must be an array of known pass names (aov_passes.hpp), each
// at most once, and at least one (an empty list is refused). Fails naming the entry otherwise.
void readAovNames(const ObjectReader& r, std::vector<std::string>& out);

}  // namespace celray
