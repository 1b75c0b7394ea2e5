#pragma once
// The raster version's diffuse textures: each texture a material names, read through toon/image
// (the same pixels and colour rule the tracer samples), uploaded once with a full mipmap chain and
// sampled trilinearly (GL_LINEAR_MIPMAP_LINEAR), as the tracer's pyramid is (toon/image/texture_pyramid.hpp);
// a texture asking for anisotropic filtering gets GL_TEXTURE_MAX_ANISOTROPY where the driver has it.
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include <celray/material.hpp>
#include "toon/raster/gl_functions.hpp"

namespace celray::raster {

class GlTextures {
public:
    explicit GlTextures(const GlFunctions& gl) : gl_(gl) {}
    ~GlTextures();  // needs the context current
    GlTextures(const GlTextures&) = delete;
    GlTextures& operator=(const GlTextures&) = delete;

    // The texture object for this image, wrap modes and filter, uploaded on first use. Throws Error
    // naming the file when it cannot be read.
    GLuint get(const TextureRef& texture);

private:
    const GlFunctions& gl_;
    std::map<std::tuple<std::string, const void*, TextureWrap, TextureWrap, TextureFilter, int>, GLuint> textures_;
};

}  // namespace celray::raster
