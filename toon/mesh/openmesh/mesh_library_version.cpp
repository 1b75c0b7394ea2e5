#include "toon/mesh/openmesh/mesh_library_version.hpp"

#include <OpenMesh/Core/System/config.h>

namespace celray {

std::string openMeshVersion() {
    return std::to_string(OM_GET_VER) + "." + std::to_string(OM_GET_MAJ) + "." + std::to_string(OM_GET_MIN);
}

}  // namespace celray
