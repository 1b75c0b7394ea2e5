#pragma once
// The scene file's and the command line's names of two toon settings parsed back: "lighting"
// ("seed", "point": lightingModeName) and a line style's "kinds" ("outline", ...: lineKindName).
// Not public: a host program sets the enums, and reads the names with the public *Name functions.
#include <string>

#include <celray/lines.hpp>
#include <celray/toon_preset.hpp>

namespace celray {

// False when the name is not a lighting mode.
bool parseLightingMode(const std::string& name, LightingMode& out);

// kLineNone for an unknown name.
LineKind parseLineKind(const std::string& name);

}  // namespace celray
