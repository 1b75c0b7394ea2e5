#pragma once
// The texture sampling the image module (libcelray_oiio.so, image_library.hpp) does for
// TextureSampler: an interface with no OpenImageIO type in it, so the sampler's callers never load
// OpenImageIO unless a scene has a texture. Failures come back as reasons, phrased to follow
// "<texture file>: " (no exception crosses the module's boundary). Private to toon/image.
#include <cstddef>
#include <string>

#include <celray/material.hpp>
#include "toon/image/texture_sampler.hpp"

namespace celray {

class TextureBackend {
public:
    virtual ~TextureBackend() = default;
    // Empty and `index` set on success; otherwise why the texture cannot be read.
    virtual std::string add(const TextureRef& texture, int& index) = 0;
    virtual glm::vec3 sample(int texture, const TextureFootprint& footprint) const = 0;
    virtual std::size_t size() const = 0;
};

}  // namespace celray
