#include <celray/turntable.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace celray {

Camera turntableCamera(const Camera& camera, int frame, int frames) {
    if (frames < 1) return camera;
    // The step as an integer first: frame 1 + k·N is exactly the camera, and the angle of a frame
    // never depends on how many frames came before it (no accumulated rotation).
    const long long step = ((static_cast<long long>(frame) - 1) % frames + frames) % frames;
    if (step == 0) return camera;
    const double angle = 2.0 * M_PI * double(step) / double(frames);
    Camera out = camera;
    if (camera.explicitMatrices) {
        // Turning the eye by +angle about the target is turning the world by −angle before the view.
        const glm::vec3 target = camera.target, up = glm::normalize(camera.up);
        glm::mat4 world = glm::translate(glm::mat4(1.0f), target);
        world = glm::rotate(world, float(-angle), up);
        world = glm::translate(world, -target);
        out.viewMatrix = camera.viewMatrix * world;
        const glm::mat4 inverseView = glm::inverse(out.viewMatrix);
        out.eye = glm::vec3(inverseView[3]);
        out.target = out.eye - glm::vec3(inverseView[2]);
        out.up = glm::vec3(inverseView[1]);
        return out;
    }
    // Rodrigues' rotation in double, so a far-off eye keeps its distance to the target.
    const glm::dvec3 axis = glm::normalize(glm::dvec3(camera.up));
    const glm::dvec3 offset = glm::dvec3(camera.eye) - glm::dvec3(camera.target);
    const double c = std::cos(angle), s = std::sin(angle);
    const glm::dvec3 turned = offset * c + glm::cross(axis, offset) * s + axis * glm::dot(axis, offset) * (1.0 - c);
    out.eye = glm::vec3(glm::dvec3(camera.target) + turned);
    return out;
}

}  // namespace celray
