#pragma once
// The uniforms of toon.frag's GENERAL_MODEL variant: the general toon model (ToonPreset::model) as flat arrays.
#include <celray/toon_preset.hpp>

#include "toon/raster/uniform_writer.hpp"

namespace celray::raster {

// Sets every model uniform `program` has (none, for the seed's programs and the probe); the
// writer's program must be in use. The ramp's texels must be loaded (loadToonRamp).
void setToonModelUniforms(const UniformWriter& u, const ToonPreset& toon);

}  // namespace celray::raster
