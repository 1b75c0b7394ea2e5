#pragma once
// The general toon model's ramp (toon.ramp): a 1-D image, read through the image module when a
// render starts, as textures are, so both back ends see the same texels and report one error.
#include <celray/toon_model.hpp>

namespace celray {

// Fills model.ramp from model.rampPath when a path is set and the texels are not read yet. Throws
// Error("<file>: ...") for a file that cannot be read or is not N x 1 (or 1 x N) pixels, N <= 256.
void loadToonRamp(ToonModel& model);

}  // namespace celray
