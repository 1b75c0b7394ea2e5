#pragma once
// The image module's texture functions (oiio_texture_sampler.cpp, oiio_texture_image.cpp), which
// oiio_image_library.cpp hands out through ImageLibrary. Private to the module.
#include <memory>
#include <string>

#include "toon/image/texture_backend.hpp"

namespace celray {

std::unique_ptr<TextureBackend> createOiioTextureBackend();
// Empty and `out` filled on success; otherwise the reason.
std::string readOiioTextureImage(const TextureRef& texture, TextureImage& out);

}  // namespace celray
