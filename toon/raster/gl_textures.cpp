#include "toon/raster/gl_textures.hpp"

#include "toon/image/texture_sampler.hpp"

namespace celray::raster {

namespace {

GLint glWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Clamp: return GL_CLAMP_TO_EDGE;
        case TextureWrap::Mirror: return GL_MIRRORED_REPEAT;
        case TextureWrap::Repeat: break;
    }
    return GL_REPEAT;
}

// GL 4.6's GL_TEXTURE_MAX_ANISOTROPY (EXT_texture_filter_anisotropic's value), not in every header.
constexpr GLenum kMaxAnisotropy = 0x84FE;

}  // namespace

GlTextures::~GlTextures() {
    for (const auto& entry : textures_) gl_.DeleteTextures(1, &entry.second);
}

GLuint GlTextures::get(const TextureRef& texture) {
    const int anisotropy = texture.filter == TextureFilter::Anisotropic ? texture.maxAnisotropy : 1;
    const auto key = std::make_tuple(texture.path, static_cast<const void*>(texture.encoded.get()), texture.wrapS, texture.wrapT,
                                     texture.filter, anisotropy);
    if (const auto it = textures_.find(key); it != textures_.end()) return it->second;
    const TextureImage image = readTextureImage(texture);
    GLuint id = 0;
    gl_.GenTextures(1, &id);
    textures_.emplace(key, id);
    gl_.BindTexture(GL_TEXTURE_2D, id);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!image.bytes.empty())
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.bytes.data());
    else
        gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.floats.data());
    gl_.check(("glTexImage2D (" + texture.path + ")").c_str());
    gl_.GenerateMipmap(GL_TEXTURE_2D);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(texture.wrapS));
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(texture.wrapT));
    gl_.check("texture setup (glGenerateMipmap, glTexParameteri)");
    if (anisotropy > 1) {
        // A driver without anisotropic filtering answers GL_INVALID_ENUM: it filters trilinearly.
        gl_.TexParameteri(GL_TEXTURE_2D, kMaxAnisotropy, anisotropy);
        for (int k = 0; k < 8 && gl_.GetError() != GL_NO_ERROR; ++k) {
        }
    }
    gl_.BindTexture(GL_TEXTURE_2D, 0);
    return id;
}

}  // namespace celray::raster
