#pragma once
// What the two texture readers (texture_sampler.cpp, texture_image.cpp) share about where a
// texture's bytes come from. Private to toon/image.
#include <cstddef>
#include <string>

#include <celray/material.hpp>

namespace celray {

// Throws Error "PATH: cannot read the texture: REASON" unless PATH is a readable regular file.
void checkTextureFile(const std::string& path);

// OpenImageIO's message up to its first line break (it may add a second line repeating the first).
std::string firstLine(const std::string& message);

// A name for an embedded image (TextureRef::encoded) that no file has, ending in the extension of
// the format its bytes start with (".png", ".jpg"...; none when unknown).
std::string embeddedTextureName(const TextureRef& texture, std::size_t serial);

}  // namespace celray
