#pragma once
// The scalar instantiation of the one shading source (shade_point.inc): F = float, M = bool. This
// is the reference every other path is held to: shadeToon, toonModelColor, keyLightIntensity and
// fillLightWeight are these templates, and the tracer's lane kernels compile the same templates
// for their lane vectors. Included by celray_shading's own sources only, which are compiled with
// the tracer's floating-point flags (CMakeLists.txt): an inline instantiation elsewhere could round
// differently.
#include <cfloat>
#include <cmath>
#include <cstddef>

#include <glm/glm.hpp>

#include "toon/shading/fill_light.hpp"
#include "toon/shading/key_light.hpp"
#include <celray/toon_model.hpp>
#include <celray/toon_preset.hpp>

namespace celray::shade {

inline float splat(float x) { return x; }
inline float select(bool mask, float a, float b) { return mask ? a : b; }
inline float sqrtLanes(float x) { return std::sqrt(x); }
inline float floorLanes(float x) { return std::floor(x); }
inline float powLanes(float x, float y) { return std::pow(x, y); }
inline float gatherAt(const float* base, float index, bool mask) { return mask ? base[int(index)] : 0.0f; }
inline bool maskNot(bool mask) { return !mask; }

#include "toon/shading/shade_point.inc"

inline glm::vec3 toVec3(const Rgb<float>& c) { return glm::vec3(c.r, c.g, c.b); }

}  // namespace celray::shade
