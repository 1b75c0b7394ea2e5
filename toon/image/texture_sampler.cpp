// TextureSampler outside the image module: the file checks here, the sampling in the module
// (oiio_texture_sampler.cpp), which is loaded only when the first texture is added, so a render
// without textures never loads OpenImageIO.
#include "toon/image/texture_sampler.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <utility>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"
#include "toon/image/image_library.hpp"
#include "toon/image/png_bytes.hpp"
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

namespace {

bool bytesStartAsPng(const std::vector<unsigned char>& bytes) {
    static const unsigned char magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    return bytes.size() >= 8 && std::memcmp(bytes.data(), magic, 8) == 0;
}

// A PNG texture is decoded once through libspng before OpenImageIO reads it. OpenImageIO's PNG
// reader goes through libpng, whose error handler it lets return, so libpng prints its own
// "libpng error: ..." line on stderr for a short or corrupt file, beside celray's one line; and
// its size limits are libpng's, not celray's. A file that passes here decodes cleanly there.
void checkPngTexture(const TextureRef& texture) {
    std::string reason;
    if (texture.encoded) {
        const std::vector<unsigned char>& bytes = *texture.encoded;
        if (!bytesStartAsPng(bytes)) return;
        reason = pngDecodeProblem(bytes.data(), bytes.size());
    } else {
        if (!startsAsPng(texture.path)) return;
        const std::string bytes = readTextFile(texture.path, "texture");
        reason = pngDecodeProblem(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    if (!reason.empty()) throw fileError(texture.path, "cannot read the texture: " + reason);
}

}  // namespace

struct TextureSampler::Impl {
    std::mutex mutex;  // creating the backend, `checked`; the backend locks its own add()
    std::unique_ptr<TextureBackend> backend;
    std::set<std::pair<std::string, const void*>> checked;  // textures checkPngTexture passed
};

TextureSampler::TextureSampler() : impl_(std::make_unique<Impl>()) {}
TextureSampler::~TextureSampler() = default;

int TextureSampler::add(const TextureRef& texture) {
    if (!texture.encoded) checkTextureFile(texture.path);
    const std::pair<std::string, const void*> key(texture.path, texture.encoded.get());
    bool checked = false;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        checked = impl_->checked.count(key) != 0;
    }
    if (!checked) {
        checkPngTexture(texture);
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->checked.insert(key);
    }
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
    checkPngTexture(texture);
    TextureImage image;
    const std::string reason = imageLibrary(texture.path).readTextureImage(texture, image);
    if (!reason.empty()) throw fileError(texture.path, reason);
    return image;
}

}  // namespace celray
