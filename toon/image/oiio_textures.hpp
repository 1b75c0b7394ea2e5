#pragma once
// The image module's texture function (oiio_texture_image.cpp), which oiio_image_library.cpp hands
// out through ImageLibrary. Private to the module.
#include <memory>
#include <string>

#include <celray/material.hpp>
#include "toon/image/texture_sampler.hpp"

namespace celray {

// Empty and `out` filled on success; otherwise the reason.
std::string readOiioTextureImage(const TextureRef& texture, TextureImage& out);

}  // namespace celray
