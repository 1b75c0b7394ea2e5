#pragma once
// Private to toon/scene: the "lines" blocks of a scene file (the scene's default style and an
// object's overrides), read strictly like the rest.
#include <celray/lines.hpp>
#include "toon/scene/object_reader.hpp"

namespace celray {

// `value` is the block: true / false, or an object of overrides on top of `style` (an object
// block turns the style on). `path` names it in errors ("lines", "objects[2].lines").
void readLineStyle(const json& value, const std::string& path, const std::string& source, LineStyle& style,
                   bool allowPriority);

}  // namespace celray
