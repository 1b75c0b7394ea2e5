#include <celray/camera.hpp>

#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include <celray/error.hpp>

namespace celray {

glm::mat4 Camera::view() const { return explicitMatrices ? viewMatrix : glm::lookAt(eye, target, up); }

bool Camera::parallel() const {
    return explicitMatrices ? projectionMatrix[3][3] != 0.0f : type == CameraType::Orthographic;
}

glm::mat4 Camera::projection(int width, int height) const {
    if (explicitMatrices) return projectionMatrix;
    if (type == CameraType::Orthographic) {
        const float halfHeight = 0.5f * size, halfWidth = halfHeight * (float(width) / float(height));
        return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, near, far);
    }
    return glm::perspective(glm::radians(fovy), float(width) / float(height), near, far);
}

Camera Camera::fromMatrices(const glm::mat4& view, const glm::mat4& projection) {
    Camera camera;
    camera.explicitMatrices = true;
    camera.viewMatrix = view;
    camera.projectionMatrix = projection;
    const glm::mat4 inverseView = glm::inverse(view);
    camera.eye = glm::vec3(inverseView[3]);
    camera.target = camera.eye - glm::vec3(inverseView[2]);
    camera.up = glm::vec3(inverseView[1]);
    return camera;
}

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The value as given ("-1e-07", "200"), not std::to_string's six decimals ("-0.000000").
std::string given(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}
}  // namespace

void validateCamera(const Camera& camera, const std::string& source) {
    auto fail = [&](const std::string& what) { throw fileError(source, "camera: " + what); };
    if (camera.turntable < 0 || camera.turntable > kMaxTurntableFrames)
        fail("turntable must be 0 (none) or the frames of a revolution, 1 to " + std::to_string(kMaxTurntableFrames) + ", got " +
             std::to_string(camera.turntable));
    if (camera.explicitMatrices) {
        const float dv = glm::determinant(camera.viewMatrix), dp = glm::determinant(camera.projectionMatrix);
        if (!std::isfinite(dv) || !std::isfinite(dp) || dv == 0.0f || dp == 0.0f)
            fail("the view and projection matrices must be finite and invertible");
        return;
    }
    if (!finite(camera.eye) || !finite(camera.target) || !finite(camera.up)) fail("eye, target and up must be finite");
    if (!std::isfinite(camera.fovy) || !std::isfinite(camera.near) || !std::isfinite(camera.far))
        fail("fovy, near and far must be finite");
    // In double: float's squared lengths overflow (and underflow) long before the coordinates do,
    // which would turn a far-away target into "parallel" or NaN.
    const glm::dvec3 forward = glm::dvec3(camera.target) - glm::dvec3(camera.eye);
    const glm::dvec3 up(camera.up);
    if (glm::length(forward) == 0.0) fail("eye and target are the same point");
    if (glm::length(up) == 0.0) fail("up is the zero vector");
    const double sine = glm::length(glm::cross(glm::normalize(forward), glm::normalize(up)));
    if (!(sine >= 1e-6)) fail("up is parallel to the view direction");
    if (!(camera.fovy > 0.0f && camera.fovy < 180.0f)) fail("fovy must be in (0, 180) degrees, got " + given(camera.fovy));
    if (camera.type == CameraType::Orthographic && !(std::isfinite(camera.size) && camera.size > 0.0f))
        fail("size (an orthographic camera's view height) must be > 0, got " + given(camera.size));
    if (!(camera.near > 0.0f)) fail("near must be > 0, got " + given(camera.near));
    if (!(camera.far > camera.near)) fail("far must be > near");
    // Both back ends build float matrices from these; values that are each fine can still overflow
    // them (eye and target 1e38 apart, near * far beyond float, a fovy of 1e-40 degrees).
    if (!finiteMatrices(camera, 1, 1)) fail("eye, target, fovy, near and far give view or projection matrices that overflow float");
}

bool finiteMatrices(const Camera& camera, int width, int height) {
    const glm::mat4 m[2] = {camera.view(), camera.projection(width, height)};
    for (const glm::mat4& matrix : m)
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(matrix[c][r])) return false;
    return true;
}

}  // namespace celray
