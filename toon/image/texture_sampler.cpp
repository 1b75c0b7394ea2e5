// TextureSampler outside the image module: the file checks here, the sampling in the module
// (oiio_texture_sampler.cpp), which is loaded only when the first texture is added, so a render
// without textures never loads OpenImageIO.
#include "toon/image/texture_sampler.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <celray/error.hpp>
#include "toon/image/image_library.hpp"
#include "toon/image/texture_backend.hpp"
#include "toon/image/texture_source.hpp"

namespace celray {

float encodeSrgb(float linear) { return srgbEncoded(linear); }

void checkTextureFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw fileError(path, "cannot read the texture: no such file");
    if (!std::filesystem::is_regular_file(path, ec)) throw fileError(path, "cannot read the texture: not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fileError(path, std::string("cannot read the texture: ") + std::strerror(errno));
}

struct TextureSampler::Impl {
    std::mutex mutex;  // creating the backend; the backend locks its own add()
    std::unique_ptr<TextureBackend> backend;
};

TextureSampler::TextureSampler() : impl_(std::make_unique<Impl>()) {}
TextureSampler::~TextureSampler() = default;

int TextureSampler::add(const TextureRef& texture) {
    if (!texture.encoded) checkTextureFile(texture.path);
    TextureBackend* backend = nullptr;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (!impl_->backend) impl_->backend = imageLibrary(texture.path).createTextureBackend();
        backend = impl_->backend.get();
    }
    int index = -1;
    const std::string reason = backend->add(texture, index);
    if (!reason.empty()) throw fileError(texture.path, reason);
    return index;
}

// Only called with an index add() returned, so the backend exists.
glm::vec3 TextureSampler::sample(int texture, const TextureFootprint& footprint) const {
    return impl_->backend->sample(texture, footprint);
}

std::size_t TextureSampler::size() const { return impl_->backend ? impl_->backend->size() : 0; }

TextureImage readTextureImage(const TextureRef& texture) {
    if (!texture.encoded) checkTextureFile(texture.path);
    TextureImage image;
    const std::string reason = imageLibrary(texture.path).readTextureImage(texture, image);
    if (!reason.empty()) throw fileError(texture.path, reason);
    return image;
}

}  // namespace celray
