#pragma once
// The scene file's and the command line's names for the output settings of
// <celray/image_output.hpp> ("raw", "srgb"; "box", "gaussian", "blackman-harris"; "TYPE:WIDTH"),
// read by the scene reader and `--color-space` / `--filter`. Not public: a host program sets the
// enums themselves, and every render entry point checks them (validateImageSettings).
#include <string>

#include <celray/image_output.hpp>

namespace celray {

// False for any other name than "raw" / "srgb".
bool parseColorSpace(const std::string& name, ColorSpace& out);

// "box", "gaussian", "blackman-harris"; false for any other name.
bool parseFilterType(const std::string& name, FilterType& out);
// The width a filter type has when none is given: box 1, gaussian 3 (sigma 0.5 px), blackman-harris 3.
float defaultFilterWidth(FilterType type);

// "TYPE" or "TYPE:WIDTH" (the --filter option). Returns an empty string on success, otherwise what
// is wrong ("unknown filter \"x\" (expected box, gaussian or blackman-harris)").
std::string parsePixelFilter(const std::string& text, PixelFilter& out);
// Empty when the width is in [kMinFilterWidth, kMaxFilterWidth], otherwise why not.
std::string checkFilterWidth(float width);

}  // namespace celray
