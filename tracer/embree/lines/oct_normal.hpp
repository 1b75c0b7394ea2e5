#pragma once
// Private to tracer/embree: a unit vector in 32 bits (octahedral mapping, 16 bits a coordinate),
// accurate to about 3e-5 radians: what the feature-line pass keeps of each pixel-centre hit's
// geometric normal, so that it never has to fetch and transform the triangle again.
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

namespace celray {

inline std::uint32_t encodeOctNormal(glm::vec3 n) {
    const float sum = std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z);
    if (!(sum > 0.0f)) return 0x80008000u;  // no direction: the +z pole's code, decoded as (0, 0, 1)
    float x = n.x / sum, y = n.y / sum;
    if (n.z < 0.0f) {
        const float fx = (1.0f - std::fabs(y)) * (x >= 0.0f ? 1.0f : -1.0f);
        const float fy = (1.0f - std::fabs(x)) * (y >= 0.0f ? 1.0f : -1.0f);
        x = fx, y = fy;
    }
    // Round to nearest by adding a half before truncating (the value is never negative here).
    auto quantize = [](float v) { return std::uint32_t((glm::clamp(v, -1.0f, 1.0f) * 0.5f + 0.5f) * 65535.0f + 0.5f); };
    return quantize(x) | (quantize(y) << 16);
}

inline glm::dvec3 decodeOctNormal(std::uint32_t code) {
    const double x = double(code & 0xFFFFu) / 65535.0 * 2.0 - 1.0;
    const double y = double(code >> 16) / 65535.0 * 2.0 - 1.0;
    const double z = 1.0 - std::fabs(x) - std::fabs(y);
    glm::dvec3 n(x, y, z);
    if (z < 0.0) {
        n.x = (1.0 - std::fabs(y)) * (x >= 0.0 ? 1.0 : -1.0);
        n.y = (1.0 - std::fabs(x)) * (y >= 0.0 ? 1.0 : -1.0);
    }
    return glm::normalize(n);
}

}  // namespace celray
