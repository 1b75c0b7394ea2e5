#pragma once
// The general toon model's ramp (toon.ramp): a 1-D image read once, through the image module, when
// the scene is loaded (loadSceneFile, a Toon's ramp= in Python) or when a host sets it here, and
// held as texels in the model (ToonModel::ramp). Renders only read the texels: both back ends see
// the same ones, and a bad file is refused before anything renders.
#include <string>

#include <celray/toon_model.hpp>

namespace celray {

// Reads `path` and makes it the model's ramp: rampPath and its texels, replacing any bands. Throws
// Error("<file>: ...") for a file that cannot be read or is not N x 1 (or 1 x N) pixels,
// N <= kMaxRampTexels; the model is unchanged then.
void setToonRamp(ToonModel& model, const std::string& path);

// Reads model.rampPath's texels when a path is set and they are not read yet (what the loaders
// call after reading a file's "ramp"); the same errors.
void loadToonRamp(ToonModel& model);

}  // namespace celray
