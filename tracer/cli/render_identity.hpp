#pragma once
// The identity a tile file records of the render it is part of, so `celray merge` can refuse
// tiles of two different renders: a 64-bit FNV-1a hash, in hex, of what decides the frame's
// pixels: the command's options (not the ones that only name outputs, pick the tile or set the
// thread count, which does not change a pixel), the scene file's bytes, the frame number, the
// frame's camera and image settings as loaded, and every object's transform and mesh data.
// A texture's bytes are not hashed (its path is, through the scene file).
#include <string>

#include <CLI/CLI.hpp>

#include <celray/scene.hpp>

namespace celray::cli {

std::string renderIdentity(const CLI::App& command, const std::string& sceneFile, const Scene& frame, int frameNumber);

}  // namespace celray::cli
