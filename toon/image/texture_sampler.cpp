#include "toon/image/texture_sampler.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>

#include <celray/error.hpp>
#include "toon/image/texture_source.hpp"

namespace celray {

float encodeSrgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f;  // negative and NaN: black
    return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

namespace {

OIIO::TextureOpt::Wrap oiioWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Clamp: return OIIO::TextureOpt::WrapClamp;
        case TextureWrap::Mirror: return OIIO::TextureOpt::WrapMirror;
        case TextureWrap::Repeat: break;
    }
    return OIIO::TextureOpt::WrapPeriodic;
}

struct OpenTexture {
    OIIO::TextureSystem::TextureHandle* handle = nullptr;
    OIIO::TextureOpt options;
    bool linear = false;  // floating-point data: encoded to sRGB after filtering
};

}  // namespace

struct TextureSampler::Impl {
    OIIO::TextureSystem* system = nullptr;
    std::vector<OpenTexture> textures;
    std::map<std::tuple<std::string, const void*, TextureWrap, TextureWrap>, int> indexOf;
    // Embedded images: the memory readers the cache reads through live as long as the cache.
    std::vector<std::unique_ptr<OIIO::Filesystem::IOMemReader>> readers;
    std::mutex mutex;  // add() only; sample() reads the finished tables
};

TextureSampler::TextureSampler() : impl_(std::make_unique<Impl>()) {
    impl_->system = OIIO::TextureSystem::create(/*shared=*/false);
    OIIO::TextureSystem& ts = *impl_->system;
    // A plain PNG has one level: the cache builds the MIP pyramid in memory, so a footprint larger
    // than a texel is filtered rather than aliased.
    ts.attribute("automip", 1);
    ts.attribute("gray_to_rgb", 1);         // a grey image is its grey in all three channels
    ts.attribute("unassociatedalpha", 1);   // colours as stored, not multiplied by alpha (unused)
    ts.attribute("max_memory_MB", 512.0f);
}

TextureSampler::~TextureSampler() {
    if (impl_ && impl_->system) OIIO::TextureSystem::destroy(impl_->system, /*teardown_imagecache=*/true);
}

int TextureSampler::add(const TextureRef& texture) {
    Impl& s = *impl_;
    std::lock_guard<std::mutex> lock(s.mutex);
    const auto key = std::make_tuple(texture.path, static_cast<const void*>(texture.encoded.get()), texture.wrapS, texture.wrapT);
    if (const auto it = s.indexOf.find(key); it != s.indexOf.end()) return it->second;

    OIIO::ustring name;
    if (texture.encoded) {
        // The cache knows files by name: a name of its own for each embedded image, with the
        // extension of the format its bytes start with, so the right reader is tried first.
        name = OIIO::ustring(embeddedTextureName(texture, s.readers.size()));
        s.readers.push_back(std::make_unique<OIIO::Filesystem::IOMemReader>(texture.encoded->data(), texture.encoded->size()));
        OIIO::ImageSpec config;
        void* proxy = s.readers.back().get();
        config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        s.system->imagecache()->add_file(name, nullptr, &config);
    } else {
        checkTextureFile(texture.path);
        name = OIIO::ustring(texture.path);
    }
    OpenTexture open;
    open.handle = s.system->get_texture_handle(name);
    const OIIO::ImageSpec* spec = open.handle ? s.system->imagespec(open.handle, nullptr) : nullptr;
    if (!spec) {
        const std::string reason = firstLine(s.system->geterror());
        throw fileError(texture.path, "cannot read the texture: " + (reason.empty() ? std::string("not an image OpenImageIO reads") : reason));
    }
    if (spec->width <= 0 || spec->height <= 0) throw fileError(texture.path, "cannot read the texture: it has no pixels");
    open.linear = spec->format.is_floating_point();
    OIIO::TextureOpt& o = open.options;
    o.swrap = oiioWrap(texture.wrapS);
    o.twrap = oiioWrap(texture.wrapT);
    // Bilinear within a level and linear between two levels: what OpenGL's
    // GL_LINEAR_MIPMAP_LINEAR does, so the raster version can filter the same way.
    o.mipmode = OIIO::TextureOpt::MipModeTrilinear;
    o.interpmode = OIIO::TextureOpt::InterpBilinear;
    o.fill = 0.0f;
    s.textures.push_back(open);
    const int index = int(s.textures.size()) - 1;
    s.indexOf.emplace(key, index);
    return index;
}

glm::vec3 TextureSampler::sample(int texture, const TextureFootprint& f) const {
    const Impl& s = *impl_;
    const OpenTexture& open = s.textures[std::size_t(texture)];
    OIIO::TextureOpt options = open.options;  // texture() may write to it
    // OpenImageIO's t runs down the image, a mesh's v up it.
    float rgb[3] = {0.0f, 0.0f, 0.0f};
    OIIO::TextureSystem::Perthread* thread = s.system->get_perthread_info();
    s.system->texture(open.handle, thread, options, f.uv.x, 1.0f - f.uv.y, f.dx.x, -f.dx.y, f.dy.x, -f.dy.y, 3, rgb);
    glm::vec3 colour(rgb[0], rgb[1], rgb[2]);
    if (open.linear) colour = glm::vec3(encodeSrgb(colour.r), encodeSrgb(colour.g), encodeSrgb(colour.b));
    return colour;
}

std::size_t TextureSampler::size() const { return impl_->textures.size(); }

}  // namespace celray
