#pragma once
// The uniforms of toon.frag's GENERAL_MODEL variant: the general toon model (ToonPreset::model) as
// one uniform struct, `model`, whose declaration is generated from the field tables
// (celray/toon_model.hpp) and filled from them, so a field declared there reaches the GLSL as
// model.<key> (model.rim.power) without a line here.
#include <string>

#include <celray/toon_preset.hpp>

#include "toon/raster/uniform_writer.hpp"

namespace celray::raster {

// The GLSL declaration of the struct types and of `uniform CelrayToonModel model;`, for the
// prologue of toon.frag's GENERAL_MODEL variants (shader_sources.cpp puts it after #version).
std::string toonModelUniformDeclaration();

// Sets every model uniform `program` has (none, for the seed's programs and the probe); the
// writer's program must be in use. The ramp's texels must be loaded (loadToonRamp).
void setToonModelUniforms(const UniformWriter& u, const ToonPreset& toon);
// The same for one model (an object's or a material's own, Scene::toonModelOf), set per draw.
void setToonModelUniforms(const UniformWriter& u, const ToonModel& model);

}  // namespace celray::raster
