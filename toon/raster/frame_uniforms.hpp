#pragma once
// The uniforms every draw of a frame shares: the camera's matrices, the key light, the preset's
// numbers, the fill lights and the general toon model, under the seed's names. Private to toon/raster.
#include <celray/scene.hpp>
#include "toon/raster/uniform_writer.hpp"

namespace celray::raster {

void setSceneUniforms(const UniformWriter& u, const Scene& scene);

}  // namespace celray::raster
