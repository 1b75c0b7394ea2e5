#pragma once
// Private to tracer/embree: which parts of a world-space edge the eye sees, by Embree occlusion rays
// (the cost Line Art spends its time on in Blender).
//
// A point is visible when it lies inside the image and in front of the near and far planes, and the
// ray from the eye straight at it meets nothing between the near plane and a little short of the point
// (the margin relative to the distance, plus a small part of the scene's extent for the float
// rounding of the vertices) but the point's own object met at a grazing angle close by (the faces a
// ray to a contour grazes). An edge is sampled every two pixels; between two samples
// that differ the change is found by bisection, to 1/128 of the spacing (1/64 px).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <celray/camera.hpp>
#include "tracer/embree/bvh/hit_object.hpp"
#include "tracer/embree/lines/mesh_strokes.hpp"

namespace celray {

class StrokeVisibility {
public:
    StrokeVisibility(RTCScene scene, const InstanceTable& instances, const Camera& camera, int width, int height, double sceneScale);

    // The visible parameter intervals [u0, u1] (u along a..b), in order, of an edge of this object;
    // adds its rays to `rays`.
    std::vector<std::pair<double, double>> visibleIntervals(const glm::dvec3& a, const glm::dvec3& b, std::uint32_t object,
                                                            std::size_t& rays) const;

    // The point's position in the image: pixels, origin top-left.
    glm::dvec2 project(const glm::dvec3& point) const;

private:
    bool visible(const glm::dvec3& point, std::uint32_t object, double localRadius) const;

    RTCScene scene_;
    const InstanceTable& instances_;
    CameraFacing facing_;
    glm::dmat4 view_;
    double near_;
    glm::dmat4 viewProjection_;
    double width_, height_, sceneScale_;
};

}  // namespace celray
