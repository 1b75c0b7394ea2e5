#include "tracer/cli/version_text.hpp"

#include <tbb/version.h>

#include <celray/version.hpp>
#include "toon/image/image_library_version.hpp"
#include "toon/image/png_bytes.hpp"
#include "toon/mesh/openmesh/mesh_library_version.hpp"
#include "tracer/embree/bvh/embree_version.hpp"

namespace celray::cli {

std::string versionText() {
    // TBB_runtime_version(): the TBB loaded at run time, which the system may update apart from celray.
    // OpenImageIO: the headers' version, since asking the library would load it and its ~260
    // dependencies (toon/image/image_library.hpp); the GL stack is loaded by raster and compare only.
    return std::string("celray ") + version() + "\nEmbree " + embreeVersion() + ", OpenImageIO " + openImageIOVersion() +
           ", OpenMesh " + openMeshVersion() + ", oneTBB " + TBB_runtime_version() + ", libspng " + pngLibraryVersion() +
           "\n" + openImageIOVersionNote() + "; EGL/OpenGL: loaded by raster and compare only";
}

}  // namespace celray::cli
