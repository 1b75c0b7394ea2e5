#pragma once
// What the shading needs to know about one visible surface point. The fields are the fragment
// shader's inputs, in view space, so a hit from Embree and a fragment from OpenGL carry the same
// numbers. The colour rules are one C++ source (shade_point.inc), compiled as the scalar reference
// shadeToon() (toon_shading.hpp) and as the tracer's lane kernels (held equal bit for bit by
// tests/tracer/packet_shading_matches_scalar_test); the GLSL is the raster version (held to the
// tracer by celray compare and tests/compare).
#include <glm/glm.hpp>

namespace celray {

struct HitRecord {
    glm::vec3 normalView{0.0f};    // fragNormal: interpolated, normal-matrix transformed, unnormalised
    glm::vec3 positionView{0.0f};  // fragPosition
    glm::vec4 lightView{0.0f};     // lightVSPosition = viewMatrix * lightPosition
    bool shadowed = false;         // a shadow ray found the light blocked
    bool flat = false;             // the triangle's three vertex normals are parallel (flatShading)
    bool parallelView = false;     // an orthographic camera: N.V reads the view direction +z, not -fragPosition
};

}  // namespace celray
