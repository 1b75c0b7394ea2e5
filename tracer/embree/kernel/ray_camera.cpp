#include "tracer/embree/kernel/ray_camera.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

namespace celray {

namespace {

double largestComponent(const glm::dvec3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }
double largestComponent(const glm::dvec4& v) { return std::max(largestComponent(glm::dvec3(v)), std::fabs(v.w)); }

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A distance along a ray as the float Embree reads, never infinite or NaN.
float finiteDistance(double t) { return std::isfinite(t) ? float(std::min(t, double(FLT_MAX))) : FLT_MAX; }

PrimaryRay noRay() { return PrimaryRay{glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f), 0.0f, -std::numeric_limits<float>::infinity()}; }

// A direct ray in double before it is rounded to float.
struct ExactRay {
    glm::dvec3 direction;  // unit length
    double tnear, tfar;
};

}  // namespace

RayCamera::RayCamera(const Camera& camera, int width, int height)
    : view_(camera.view()), projection_(camera.projection(width, height)), width_(width), height_(height),
      explicitMatrices_(camera.explicitMatrices) {
    // Double precision keeps the far-plane point accurate when far / near is large.
    inverseViewProjection_ = glm::inverse(glm::dmat4(projection_) * glm::dmat4(view_));
    // glm::lookAt's basis and glm::perspective's extents, but in double and without the matrices.
    eye_ = glm::dvec3(camera.eye);
    forward_ = glm::normalize(glm::dvec3(camera.target) - eye_);
    const glm::dvec3 right = glm::normalize(glm::cross(forward_, glm::dvec3(camera.up)));
    orthographic_ = !camera.explicitMatrices && camera.type == CameraType::Orthographic;
    const double halfHeight = orthographic_ ? 0.5 * double(camera.size) : std::tan(glm::radians(double(camera.fovy)) / 2.0);
    right_ = right * (halfHeight * double(float(width) / float(height)));
    up_ = glm::cross(right, forward_) * halfHeight;
    near_ = camera.near;
    far_ = camera.far;
    unprojects_ = unprojectionHolds();
}

PrimaryRay RayCamera::ray(double windowX, double windowY) const {
    const double ndcX = 2.0 * windowX / width_ - 1.0;
    const double ndcY = 2.0 * windowY / height_ - 1.0;
    return unprojects_ ? unprojected(ndcX, ndcY) : direct(ndcX, ndcY);
}

RayCamera::Row RayCamera::row(double windowY) const {
    const double ndcY = 2.0 * windowY / height_ - 1.0;
    return Row{inverseViewProjection_ * glm::dvec4(0.0, ndcY, -1.0, 1.0), inverseViewProjection_ * glm::dvec4(0.0, ndcY, 1.0, 1.0),
               inverseViewProjection_[0], width_};
}

PrimaryRay RayCamera::unprojected(double ndcX, double ndcY) const {
    glm::dvec4 nearPoint = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    glm::dvec4 farPoint = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 n = glm::dvec3(nearPoint) / nearPoint.w;
    const glm::dvec3 f = glm::dvec3(farPoint) / farPoint.w;
    return PrimaryRay{glm::vec3(n), glm::vec3(f - n)};
}

PrimaryRay RayCamera::direct(double ndcX, double ndcY) const {
    if (orthographic_) {
        const glm::dvec3 origin = eye_ + ndcX * right_ + ndcY * up_;
        return PrimaryRay{glm::vec3(origin), glm::vec3(forward_), finiteDistance(near_), finiteDistance(far_)};
    }
    if (!explicitMatrices_) {
        const glm::dvec3 d = forward_ + ndcX * right_ + ndcY * up_;  // unit depth along the view direction
        const double length = glm::length(d);
        return PrimaryRay{glm::vec3(eye_), glm::vec3(d / length), finiteDistance(near_ * length), finiteDistance(far_ * length)};
    }
    // A host's own matrices (perhaps not a perspective at all): the near point, and the direction
    // of the clip-space segment at it. For homogeneous N and F the point (N + s (F - N)) projects
    // to n + s (F.xyz N.w - N.xyz F.w) / N.w^2 + O(s^2), so that direction is finite and right
    // even where F.w is zero (a far plane at infinity). Each point is scaled to its largest
    // component first (a positive factor: the side of w is kept) so no product overflows.
    glm::dvec4 N = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    glm::dvec4 F = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    if (!(largestComponent(N) > 0.0) || !(largestComponent(F) > 0.0)) return noRay();
    N /= largestComponent(N);
    F /= largestComponent(F);
    const glm::dvec3 origin = glm::dvec3(N) / N.w;
    const glm::dvec3 d = glm::dvec3(F) * N.w - glm::dvec3(N) * F.w;
    const double length = glm::length(d);
    if (!finite(origin) || largestComponent(origin) > kMaxRayComponent || !(length > 0.0) || !std::isfinite(length)) return noRay();
    // Past a far plane that rounded to or beyond infinity, the ray runs as far as float goes.
    const double farDistance = N.w * F.w > 0.0 ? glm::length(glm::dvec3(F) / F.w - origin) : INFINITY;
    return PrimaryRay{glm::vec3(origin), glm::vec3(d / length), 0.0f, finiteDistance(farDistance)};
}

bool RayCamera::unprojectionHolds() const {
    for (int corner = 0; corner < 4; ++corner) {
        const double ndcX = (corner & 1) ? 1.0 : -1.0, ndcY = (corner & 2) ? 1.0 : -1.0;
        const glm::dvec4 N = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
        const glm::dvec4 F = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
        // With w of one sign over the view, every ray lies between the corners' (the near and far
        // points are ratios of linear functions of ndc), so bounding the corners bounds them all.
        if (!(N.w * F.w > 0.0)) return false;
        const glm::dvec3 n = glm::dvec3(N) / N.w, f = glm::dvec3(F) / F.w;
        if (!finite(n) || !finite(f)) return false;
        if (largestComponent(n) > kMaxUnprojectedPoint || largestComponent(f) > kMaxUnprojectedPoint) return false;
        if (explicitMatrices_) continue;
        // Finite is not enough: an eye at 1e12 gives finite rays that point anywhere. They must be
        // the camera's own rays, within what float matrices can hold (the raster draws with those).
        const glm::dvec3 d = orthographic_ ? forward_ : forward_ + ndcX * right_ + ndcY * up_;
        const double length = glm::length(d);
        const glm::dvec3 direction = d / length;
        const double tnear = near_ * length, tfar = far_ * length;
        const glm::dvec3 segment = f - n;
        if (orthographic_) {  // parallel rays from the view's rectangle on the near plane
            if (!(glm::length(segment) > 0.0) || glm::dot(glm::normalize(segment), forward_) < 1.0 - 1e-8) return false;
            const glm::dvec3 start = eye_ + ndcX * right_ + ndcY * up_ + near_ * forward_;
            if (glm::length(n - start) > 1e-3 * (near_ + glm::length(right_) + glm::length(up_)) + 1e-6 * largestComponent(eye_)) return false;
            if (!(std::fabs(glm::length(segment) - (far_ - near_)) <= 1e-2 * (far_ - near_))) return false;
            continue;
        }
        const double segmentLength = glm::length(segment);
        if (!(segmentLength > 0.0) || glm::dot(segment / segmentLength, direction) < 1.0 - 1e-8) return false;
        if (glm::length(n - (eye_ + tnear * direction)) > 1e-3 * tnear + 1e-6 * largestComponent(eye_)) return false;
        if (!(std::fabs(segmentLength - (tfar - tnear)) <= 1e-2 * (tfar - tnear))) return false;
    }
    return true;
}

}  // namespace celray
