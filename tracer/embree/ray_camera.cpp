#include "tracer/embree/ray_camera.hpp"

namespace celray {

RayCamera::RayCamera(const Camera& camera, int width, int height)
    : view_(camera.view()), projection_(camera.projection(width, height)), width_(width), height_(height) {
    // Double precision keeps the far-plane point accurate when far / near is large.
    inverseViewProjection_ = glm::inverse(glm::dmat4(projection_) * glm::dmat4(view_));
}

PrimaryRay RayCamera::ray(double windowX, double windowY) const {
    const double ndcX = 2.0 * windowX / width_ - 1.0;
    const double ndcY = 2.0 * windowY / height_ - 1.0;
    glm::dvec4 nearPoint = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
    glm::dvec4 farPoint = inverseViewProjection_ * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
    const glm::dvec3 n = glm::dvec3(nearPoint) / nearPoint.w;
    const glm::dvec3 f = glm::dvec3(farPoint) / farPoint.w;
    return PrimaryRay{glm::vec3(n), glm::vec3(f - n)};
}

}  // namespace celray
