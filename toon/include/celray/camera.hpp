#pragma once
// The camera is exactly glm::lookAt and glm::perspective (or glm::ortho), the matrices the raster
// version uploads.
#include <string>

#include <glm/glm.hpp>

namespace celray {

// The most frames a turntable revolution may have (a 0.001° step).
inline constexpr int kMaxTurntableFrames = 360000;

enum class CameraType { Perspective, Orthographic };

struct Camera {
    glm::vec3 eye{0.0f, 1.0f, 4.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy = 45.0f;   // vertical, degrees
    float near = 0.1f;
    float far = 100.0f;
    // Frames a revolution of a turntable (the scene file's camera.turntable; 0: none): frame K of a
    // sequence is turntableCamera(camera, K, turntable) (<celray/turntable.hpp>). Not read by
    // view()/projection(): this camera is frame 1.
    int turntable = 0;
    // Orthographic: glm::ortho over a view `size` world units high (its width size * width / height),
    // centred on the line from eye to target; fovy is then unused.
    CameraType type = CameraType::Perspective;
    float size = 2.0f;

    // A program that plugs celray in beside its own raster back end hands over the exact matrices
    // it uploads; then eye/target/up/fovy are ignored and near/far are read from the projection.
    bool explicitMatrices = false;
    glm::mat4 viewMatrix{1.0f};
    glm::mat4 projectionMatrix{1.0f};

    glm::mat4 view() const;
    glm::mat4 projection(int width, int height) const;
    // The rays are parallel (an orthographic type, or explicit matrices whose projection keeps
    // w = 1): the direction towards the eye is view space's +z at every point, not -fragPosition.
    bool parallel() const;

    static Camera fromMatrices(const glm::mat4& view, const glm::mat4& projection);
};

// Throws Error("<source>: camera: ...") for eye = target, up parallel to the view direction,
// fovy outside (0, 180), near <= 0, far <= near, an orthographic size <= 0, non-finite values or
// turntable outside [0, kMaxTurntableFrames].
void validateCamera(const Camera& camera, const std::string& source);

// True when view() and projection(width, height) hold only finite values.
bool finiteMatrices(const Camera& camera, int width, int height);

}  // namespace celray
