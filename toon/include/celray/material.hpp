#pragma once
// Material exactly as the seed's uniforms name it, so a scene file, the GLSL program and the
// tracer all speak of the same numbers (the light: celray/lights.hpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <celray/lines.hpp>
#include <celray/toon_model.hpp>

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

// A clean toon glass (trace only): the surface shows what it refracts, tinted, and what it reflects,
// shared by the exact dielectric Fresnel reflectance for unpolarised light at the index `ior`.
struct Glass {
    bool enabled = false;
    float ior = 1.5f;             // the index of refraction inside (outside is 1)
    glm::vec3 tint{1.0f};         // multiplies the refracted light, once per crossing of the surface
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
    // The material's own styles for its triangles (a scene file's "lines" and "toon" blocks of the
    // material, merged key by key over its object's): material over object over scene. Unset: the
    // object's. Held resolved, so a back end looks one up per object and slot, never merges.
    std::optional<LineStyle> lines;
    std::optional<ToonModel> toon;  // only under a preset with the general model (cel, soft)
    // Ray-traced effects (not seed uniforms; the raster back end does not draw them): the share of
    // the toon colour replaced by what the mirror sees, that reflection's tint, and a glass that
    // takes the place of the toon colour. 0 and disabled: the toon colour alone, bit for bit.
    float mirror = 0.0f;
    glm::vec3 mirrorTint{1.0f};
    Glass glass;
    bool traced() const { return mirror > 0.0f || glass.enabled; }
};

}  // namespace celray
