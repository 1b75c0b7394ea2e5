#pragma once
// A turntable: the camera orbits its target about its own up axis, `frames` frames a revolution,
// frame 1 being the camera itself. Library code so every host (CLI, Python, Blender) turns the
// same way: frame K of an N-frame turntable is the same camera wherever it is asked for.
#include <celray/camera.hpp>

namespace celray {

// The camera of frame `frame` (1-based; any integer, taken modulo `frames`) of a turntable of
// `frames` frames a revolution (frames >= 1). Frame 1 (and 1 + k·frames) returns the camera
// unchanged, bit for bit. The eye turns by 2π·(frame−1)/frames about the line through the target
// along up, counter-clockwise seen from above (up towards the viewer); target, up, fovy, near and
// far stay, and so does the eye's distance to the target, so the clip planes keep fitting. A camera
// given as explicit matrices turns the same way (its view matrix composed with the rotation).
Camera turntableCamera(const Camera& camera, int frame, int frames);

}  // namespace celray
