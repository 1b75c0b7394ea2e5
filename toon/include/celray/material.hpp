#pragma once
// Material and light exactly as the seed's uniforms name them, so a scene file, the GLSL program
// and the tracer all speak of the same numbers.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace celray {

// How texture coordinates outside [0, 1] map into the image (glTF's sampler wrap modes).
enum class TextureWrap { Repeat, Clamp, Mirror };

// How a pixel's footprint is filtered: trilinear by OpenGL's rule (GL_LINEAR_MIPMAP_LINEAR), or
// anisotropic (several trilinear samples along the footprint's long axis, for grazing faces).
enum class TextureFilter { Trilinear, Anisotropic };

// An image file that gives a material's diffuse colour at each texture coordinate. Empty path: none.
struct TextureRef {
    std::string path;  // absolute, or relative to the working folder (loaders resolve it against their file)
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    TextureFilter filter = TextureFilter::Trilinear;
    int maxAnisotropy = 16;  // Anisotropic: at most this many samples along the long axis (1 to 16)
    // The encoded file (PNG, JPEG...) when the image is embedded in its mesh file (a glTF .glb or
    // data URI) rather than a file of its own; `path` then names it for messages and caches.
    std::shared_ptr<const std::vector<unsigned char>> encoded;
    bool empty() const { return path.empty(); }
};

struct Material {
    glm::vec3 ambientColor{0.1f, 0.05f, 0.05f};
    glm::vec3 diffuseColor{0.8f, 0.3f, 0.2f};
    glm::vec3 specularColor{1.0f, 1.0f, 1.0f};
    glm::vec3 emissionColor{0.0f, 0.0f, 0.0f};
    float opacity = 1.0f;
    float shininess = 2.5f;
    // Multiplies diffuseColor where the mesh has texture coordinates (not a seed uniform: the seed
    // has no textures, so an empty reference keeps its look exact).
    TextureRef diffuseTexture;
};

// The cone of a spot key light (Light::spot), in world space.
struct LightCone {
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light travels; not the zero vector
    float innerAngle = 0.0f;   // degrees from the axis: full light inside
    float outerAngle = 30.0f;  // degrees: no light outside, a smooth falloff between
};

struct Light {
    // The seed's lightPosition uniform: world space, w = 1 a point, w = 0 a direction.
    glm::vec4 position{3.0f, 4.0f, 5.0f, 1.0f};
    glm::vec3 color{1.0f, 1.0f, 1.0f};
    float ambientStrength = 0.1f;
    // Whether this light casts shadows; unset: the scene's "shadows" (set by a "lights" entry).
    std::optional<bool> shadows;
    // Not seed uniforms: the band intensity becomes max(0, N.L) * intensity * cone
    // (toon/shading/key_light.hpp). With intensity 1 and no cone, the seed's own computation runs.
    float intensity = 1.0f;          // not negative
    std::optional<LightCone> spot;  // set: a spot light at `position` (w = 1), lighting its cone only
};

}  // namespace celray
