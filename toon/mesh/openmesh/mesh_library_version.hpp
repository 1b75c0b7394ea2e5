#pragma once
// The OpenMesh celray was built against, for `celray --version` (its headers stay in this folder).
#include <string>

namespace celray {

std::string openMeshVersion();  // "9.0.0"

}  // namespace celray
