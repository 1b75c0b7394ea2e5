#include "tracer/cli/version_text.hpp"

#include <tbb/version.h>

#include <celray/version.hpp>
#include "toon/image/image_library_version.hpp"
#include "toon/mesh/mesh_library_version.hpp"
#include "tracer/embree/embree_version.hpp"

namespace celray::cli {

std::string versionText() {
    // TBB_runtime_version(): the TBB loaded at run time, which the system may update apart from celray.
    return std::string("celray ") + version() + "\nEmbree " + embreeVersion() + ", OpenImageIO " + openImageIOVersion() +
           ", OpenMesh " + openMeshVersion() + ", oneTBB " + TBB_runtime_version();
}

}  // namespace celray::cli
