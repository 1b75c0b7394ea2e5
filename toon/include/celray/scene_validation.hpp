#pragma once
// Checks made once every source of settings (scene file, command line) has been applied, before
// anything large is allocated.
#include <cstddef>
#include <string>

#include <celray/scene.hpp>

namespace celray {

constexpr int kMaxImageSide = 32768;
constexpr int kMaxSamples = 16;

// The largest coordinate, after an object's transform, that a vertex may have, and that the eye
// and a point light may have. Embree's triangle test forms products of a vertex's distance from the
// ray origin and two edge vectors in float (T = dot(v0 - org, Ng), Ng = cross(e1, e0)): a triangle
// 2e12 across seen from 1e13 overflows them (3.4e38) and is missed; Embree also asserts on rays
// whose origin or direction exceeds about 1.8e18. At these limits the largest such product is
// about 1e35, a hundredth of the float range; extreme_cameras_test renders at them.
constexpr float kMaxGeometryCoordinate = 1e11f;
constexpr float kMaxViewCoordinate = 1e12f;

// Throws Error("<source>: image: ...") for a size of 0 or less, a side above kMaxImageSide, or a
// framebuffer larger than half the memory celray may use: the machine's, or less under ulimit -v or a
// control group's limit (the message gives the size it would need).
void validateImageSettings(const ImageSettings& image, const std::string& source);

// A line style's values within the scene file's limits; `where` names it ("lines",
// "objects[2].lines"). Throws Error("<source>: <where>: <what>").
void validateLineStyle(const LineStyle& style, const std::string& source, const std::string& where);

// Everything but the geometry: camera, image, the lights (validateLights, celray/lights.hpp; the
// key not at the eye, which leaves the seed's light direction undefined), the toon thresholds and model
// (validateToonModel), the line styles, and the reach of the eye and the light
// (kMaxViewCoordinate). Cheap, so every render entry point calls it on the Scene it is given: a
// host that sets 17 bands, a negative line width or a NaN light position gets Error naming the field.
void validateSettings(const Scene& scene);

// validateGeometry, validateSettings, at least one object, and every material slot a
// mesh uses present in its object's "materials".
void validateScene(const Scene& scene);

// The part of validateScene that reads only the objects: affine models, and every object's extent
// within kMaxGeometryCoordinate (what the BVH build may be given).
void validateGeometry(const Scene& scene);

}  // namespace celray
