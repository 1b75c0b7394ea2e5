#pragma once
// `--quality NAME` as the command line reads it and the bench prints it ("low", "medium",
// "high"): the names of <celray/trace.hpp>'s BuildQuality. Not public: a host program sets
// BuildOptions::quality.
#include <string>

#include <celray/trace.hpp>

namespace celray {

const char* buildQualityName(BuildQuality quality);
// False for any other name.
bool parseBuildQuality(const std::string& name, BuildQuality& out);

}  // namespace celray
