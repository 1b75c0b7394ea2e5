#pragma once
// Primary rays that sample exactly where OpenGL rasterisation samples: a window position
// (x + 0.5, y + 0.5) with the origin at the bottom-left is taken to NDC and, for an ordinary
// camera, unprojected through inverse(projection * view) onto the near and far planes. That ray
// runs from the near-plane point (t = 0) to the far-plane point (t = 1), the clip volume's depth
// range, and is what the raster version draws bit for bit.
//
// Unprojecting breaks down where the float projection does: with far / near above about 3e7 the
// far plane's w rounds to zero (the far point goes to infinity), and an eye far from the origin
// (1e12 with near 0.1) leaves f - n as the difference of two nearly equal huge numbers. Embree asserts on a
// non-finite or huge ray, so the constructor checks the four corners of the view (a ratio of
// linear functions with one-signed w takes its extremes there) and, where unprojection would give
// a ray that is not finite, not within range or not where the camera looks, switches to direct
// rays: the origin the eye, the direction built in double from the camera's basis and normalised,
// and tnear / tfar the distances to the planes along it, clamped to finite float.
#include <glm/glm.hpp>

#include <celray/camera.hpp>

namespace celray {

struct PrimaryRay {
    glm::vec3 origin;
    glm::vec3 direction;  // unprojected: far point - near point (not normalised); direct: unit length
    float tnear = 0.0f, tfar = 1.0f;  // tfar = -inf: no ray can be made (the lane is skipped)
};

// Embree's bound on |origin| and |direction| components (FLT_LARGE, 1.844e18), with a margin for
// the rounding between these checks and the float the ray is stored in.
constexpr double kMaxRayComponent = 1.0e18;
// The largest near or far point an unprojected ray may have: its direction (far - near) enters
// Embree's float triangle test as a factor beside a vertex distance and an edge, so a long one
// overflows it for geometry at the coordinate limits (scene_validation.hpp); beyond this the rays
// are direct, of unit length.
constexpr double kMaxUnprojectedPoint = 5.0e12;

class RayCamera {
public:
    RayCamera(const Camera& camera, int width, int height);

    // windowX, windowY in OpenGL window coordinates (origin bottom-left, pixel centres at +0.5).
    PrimaryRay ray(double windowX, double windowY) const;

    // False where the rays are direct (see above); PrimaryRayGrid tables only unprojected rays.
    bool unprojects() const { return unprojects_; }

    // Unprojected rays along one row of window positions, for code that makes many of them (the
    // feature-line pass): the homogeneous near and far points are linear in x, so a ray costs a
    // multiply-add per component and the perspective divides. Only where unprojects(); the rays
    // equal ray()'s to rounding.
    struct Row {
        glm::dvec4 nearBase, farBase, step;  // at ndcX = 0, and per unit of ndcX
        double width;
    };
    Row row(double windowY) const;
    static PrimaryRay rayInRow(const Row& row, double windowX) {
        const double ndcX = 2.0 * windowX / row.width - 1.0;
        const glm::dvec4 nearPoint = row.nearBase + ndcX * row.step, farPoint = row.farBase + ndcX * row.step;
        const glm::dvec3 n = glm::dvec3(nearPoint) / nearPoint.w;
        const glm::dvec3 f = glm::dvec3(farPoint) / farPoint.w;
        return PrimaryRay{glm::vec3(n), glm::vec3(f - n)};
    }

    const glm::mat4& view() const { return view_; }
    const glm::mat4& projection() const { return projection_; }

private:
    PrimaryRay unprojected(double ndcX, double ndcY) const;
    PrimaryRay direct(double ndcX, double ndcY) const;
    bool unprojectionHolds() const;

    glm::mat4 view_, projection_;
    glm::dmat4 inverseViewProjection_;
    double width_, height_;
    bool explicitMatrices_;
    // The direct rays of a lookAt / perspective camera, in double.
    glm::dvec3 eye_, forward_, right_, up_;  // right_ and up_ scaled by the half-extent of the view at depth 1
    double near_, far_;
    // Orthographic: every ray runs along forward_ from eye_ + ndcX right_ + ndcY up_ (then right_
    // and up_ are the view's half-extents in world units).
    bool orthographic_ = false;
    bool unprojects_ = true;
};

}  // namespace celray
