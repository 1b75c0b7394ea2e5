#include "toon/scene/framing.hpp"

#include <algorithm>
#include <cmath>

namespace celray {

BoundingSphere boundingSphere(const TriangleMesh& mesh) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    BoundingSphere sphere;
    sphere.center = 0.5f * (lo + hi);
    for (const glm::vec3& p : mesh.positions) sphere.radius = std::max(sphere.radius, glm::length(p - sphere.center));
    return sphere;
}

void frameSphere(Scene& scene, const BoundingSphere& sphere) {
    const float radius = sphere.radius > 0.0f ? sphere.radius : 1.0f;
    Camera& camera = scene.camera;
    camera.fovy = 45.0f;
    const float aspect = float(scene.image.width) / float(scene.image.height);
    const float halfVertical = glm::radians(camera.fovy) * 0.5f;
    const float halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
    const float halfAngle = std::min(halfVertical, halfHorizontal);
    const float distance = radius / (0.9f * std::sin(halfAngle));
    const glm::vec3 direction = glm::normalize(glm::vec3(0.35f, 0.45f, 1.0f));
    camera.target = sphere.center;
    camera.eye = sphere.center + direction * distance;
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
    camera.near = std::max(distance - 1.5f * radius, distance * 1e-3f);
    camera.far = distance + 1.5f * radius;

    const glm::vec3 right = glm::normalize(glm::cross(-direction, camera.up));
    const glm::vec3 up = glm::cross(right, -direction);
    // In view space the seed's light direction is then (0.4, 0.5, 0.77): from the upper right, in front.
    scene.light.position = glm::vec4(camera.eye + (0.4f * right + 0.5f * up + 0.77f * direction) * distance, 1.0f);
}

}  // namespace celray
