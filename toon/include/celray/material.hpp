#pragma once
// Material and light exactly as the seed's uniforms name them, so a scene file, the GLSL program
// and the tracer all speak of the same numbers.
#include <glm/glm.hpp>

namespace celray {

struct Material {
    glm::vec3 ambientColor{0.1f, 0.05f, 0.05f};
    glm::vec3 diffuseColor{0.8f, 0.3f, 0.2f};
    glm::vec3 specularColor{1.0f, 1.0f, 1.0f};
    glm::vec3 emissionColor{0.0f, 0.0f, 0.0f};
    float opacity = 1.0f;
    float shininess = 2.5f;
};

struct Light {
    // The seed's lightPosition uniform: world space, w = 1 a point, w = 0 a direction.
    glm::vec4 position{3.0f, 4.0f, 5.0f, 1.0f};
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    float ambientStrength = 0.1f;
};

}  // namespace celray
