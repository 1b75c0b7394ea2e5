#pragma once
// File names as celray reads them: formats are chosen by extension, case-insensitively.
#include <string>

namespace celray {

// The extension of the file name, with its dot, in lower case: "Model.PLY" -> ".ply"; "" when the
// name has none (a leading dot, as in ".hidden", is not an extension).
std::string lowerExtension(const std::string& path);

}  // namespace celray
