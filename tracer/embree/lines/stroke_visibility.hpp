#pragma once
// Private to tracer/embree: which parts of a world-space edge the eye sees, by Embree occlusion rays
// (the cost Line Art spends its time on in Blender).
//
// A point is visible when it lies inside the image and in front of the near and far planes, and the
// camera ray through its pixel meets nothing between the near plane and a little short of the point:
// the margin is relative to the distance (so grazing rays along the point's own faces, which meet
// them only at the point, stay clear of them at any scale) plus a small part of the scene's extent
// (the float rounding of the vertices). An edge is sampled about once a pixel; between two samples
// that differ the change is found by bisection, to 1/256 of the sample spacing.
#include <cstddef>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "tracer/embree/kernel/ray_camera.hpp"

namespace celray {

class StrokeVisibility {
public:
    StrokeVisibility(RTCScene scene, const Camera& camera, int width, int height, double sceneScale);

    // The edge's visible parameter intervals [u0, u1] (u along a..b), in order; adds its rays to `rays`.
    std::vector<std::pair<double, double>> visibleIntervals(const glm::dvec3& a, const glm::dvec3& b, std::size_t& rays) const;

    // The point's position in the image: pixels, origin top-left.
    glm::dvec2 project(const glm::dvec3& point) const;

private:
    bool visible(const glm::dvec3& point) const;

    RTCScene scene_;
    RayCamera camera_;
    glm::dmat4 viewProjection_;
    double width_, height_, sceneScale_;
};

}  // namespace celray
