#pragma once
// Primary rays that sample exactly where OpenGL rasterisation samples: a window position
// (x + 0.5, y + 0.5) with the origin at the bottom-left is taken to NDC and unprojected through
// inverse(projection * view) onto the near and far planes. The ray runs from the near-plane point
// (t = 0) to the far-plane point (t = 1), which is the clip volume's depth range.
#include <glm/glm.hpp>

#include <celray/camera.hpp>

namespace celray {

struct PrimaryRay {
    glm::vec3 origin;
    glm::vec3 direction;  // far point - near point, not normalised
};

class RayCamera {
public:
    RayCamera(const Camera& camera, int width, int height);

    // windowX, windowY in OpenGL window coordinates (origin bottom-left, pixel centres at +0.5).
    PrimaryRay ray(double windowX, double windowY) const;

    const glm::mat4& view() const { return view_; }
    const glm::mat4& projection() const { return projection_; }

private:
    glm::mat4 view_, projection_;
    glm::dmat4 inverseViewProjection_;
    double width_, height_;
};

}  // namespace celray
