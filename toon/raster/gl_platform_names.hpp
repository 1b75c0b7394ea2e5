#pragma once
// `--gl-platform NAME` as the command line reads it ("auto", "device", "surfaceless"): the names
// of <celray/raster.hpp>'s GlPlatform. Not public: a host program sets RasterOptions::platform.
#include <string>

#include <celray/raster.hpp>

namespace celray {

// False for any other name.
bool parseGlPlatform(const std::string& name, GlPlatform& out);
const char* glPlatformName(GlPlatform platform);

}  // namespace celray
