// Inside the image module: texture sampling through OpenImageIO's TextureSystem, for TextureSampler
// (texture_sampler.cpp) through TextureBackend.
#include "toon/image/oiio_textures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>

#include "toon/image/image_limits.hpp"
#include "toon/image/texture_source.hpp"

namespace celray {

namespace {

OIIO::TextureOpt::Wrap oiioWrap(TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::Clamp: return OIIO::TextureOpt::WrapClamp;
        case TextureWrap::Mirror: return OIIO::TextureOpt::WrapMirror;
        case TextureWrap::Repeat: break;
    }
    return OIIO::TextureOpt::WrapPeriodic;
}

// The header's claim, checked before the cache allocates for it (image_limits.hpp).
std::string claimProblem(const OIIO::ImageSpec& spec, OIIO::TextureSystem::TextureHandle* handle, std::uint64_t fileBytes,
                         OIIO::TextureSystem& system) {
    std::string problem = claimedSizeProblem(spec.width, spec.height);
    OIIO::ustring format;
    if (problem.empty() && system.get_texture_info(handle, nullptr, 0, OIIO::ustring("fileformat"), OIIO::TypeDesc::STRING, &format) &&
        format == "png")
        problem = pngContentProblem(spec.width, spec.height, 1, fileBytes);  // 1 bit a pixel: the least a PNG stores
    return problem;
}

struct OpenTexture {
    OIIO::TextureSystem::TextureHandle* handle = nullptr;
    OIIO::TextureOpt options;
    bool linear = false;  // floating-point data: encoded to sRGB after filtering
    float width = 1.0f, height = 1.0f;  // the finest level's texels
    int coarsest = 0;                   // the 1x1 level of the pyramid
};

class OiioTextureBackend final : public TextureBackend {
public:
    OiioTextureBackend();
    ~OiioTextureBackend() override;
    std::string add(const TextureRef& texture, int& index) override;
    glm::vec3 sample(int texture, const TextureFootprint& footprint) const override;
    std::size_t size() const override { return textures.size(); }

private:
    OIIO::TextureSystem* system = nullptr;
    std::vector<OpenTexture> textures;
    std::map<std::tuple<std::string, const void*, TextureWrap, TextureWrap>, int> indexOf;
    // Embedded images: the memory readers the cache reads through live as long as the cache.
    std::vector<std::unique_ptr<OIIO::Filesystem::IOMemReader>> readers;
    std::mutex mutex;  // add() only; sample() reads the finished tables
};

OiioTextureBackend::OiioTextureBackend() {
    system = OIIO::TextureSystem::create(/*shared=*/false);
    OIIO::TextureSystem& ts = *system;
    // A plain PNG has one level: the cache builds the MIP pyramid in memory, so a footprint larger
    // than a texel is filtered rather than aliased.
    ts.attribute("automip", 1);
    ts.attribute("gray_to_rgb", 1);         // a grey image is its grey in all three channels
    ts.attribute("unassociatedalpha", 1);   // colours as stored, not multiplied by alpha (unused)
    ts.attribute("max_memory_MB", 512.0f);
}

OiioTextureBackend::~OiioTextureBackend() {
    if (system) OIIO::TextureSystem::destroy(system, /*teardown_imagecache=*/true);
}

std::string OiioTextureBackend::add(const TextureRef& texture, int& index) {
    OiioTextureBackend& s = *this;
    std::lock_guard<std::mutex> lock(s.mutex);
    const auto key = std::make_tuple(texture.path, static_cast<const void*>(texture.encoded.get()), texture.wrapS, texture.wrapT);
    if (const auto it = s.indexOf.find(key); it != s.indexOf.end()) {
        index = it->second;
        return {};
    }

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
        name = OIIO::ustring(texture.path);  // TextureSampler::add checked it is a readable file
    }
    OpenTexture open;
    open.handle = s.system->get_texture_handle(name);
    const OIIO::ImageSpec* spec = open.handle ? s.system->imagespec(open.handle, nullptr) : nullptr;
    if (!spec) {
        const std::string reason = firstLine(s.system->geterror());
        return "cannot read the texture: " + (reason.empty() ? std::string("not an image OpenImageIO reads") : reason);
    }
    if (spec->width <= 0 || spec->height <= 0) return "cannot read the texture: it has no pixels";
    if (const std::string claim = claimProblem(*spec, open.handle, textureFileBytes(texture), *s.system); !claim.empty())
        return "cannot read the texture: " + claim;
    // The cache reads a file's pixels on the first lookup, and a failure there only makes the
    // lookups return the fill colour: a truncated or corrupt texture rendered black with exit 0
    // while the raster version refused it. One pixel read now makes the cache decode the image
    // (an untiled file is one tile), so both back ends refuse the file before the render starts.
    float pixel[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    if (!s.system->imagecache()->get_pixels(name, 0, 0, spec->x, spec->x + 1, spec->y, spec->y + 1, spec->z, spec->z + 1, 0,
                                            std::min(spec->nchannels, 4), OIIO::TypeDesc::FLOAT, pixel)) {
        const std::string reason = reasonLine(s.system->imagecache()->geterror(), name.string());
        return "cannot read the texture: " + (reason.empty() ? std::string("the file ends early or is corrupt") : reason);
    }
    open.linear = spec->format.is_floating_point();
    open.width = float(spec->width);
    open.height = float(spec->height);
    open.coarsest = int(std::floor(std::log2(float(std::max(spec->width, spec->height)))));
    OIIO::TextureOpt& o = open.options;
    o.swrap = oiioWrap(texture.wrapS);
    o.twrap = oiioWrap(texture.wrapT);
    // Bilinear lookups in one level each; sample() picks the levels and blends them.
    o.mipmode = OIIO::TextureOpt::MipModeOneLevel;
    o.interpmode = OIIO::TextureOpt::InterpBilinear;
    o.fill = 0.0f;
    s.textures.push_back(open);
    index = int(s.textures.size()) - 1;
    s.indexOf.emplace(key, index);
    return {};
}

// Trilinear filtering by OpenGL's rule (GL 3.3 core, 3.8.11), so the raster version's
// GL_LINEAR_MIPMAP_LINEAR agrees: the level of detail is log2 of the longer of the footprint's two
// sides in texels of the finest level; at or below 0 the finest level alone (magnification), else
// the two levels around it blended by its fraction. OpenImageIO's own trilinear mode picks and
// blends its levels by another rule (the widths, not their logarithm), which left about 10 % of
// a textured box's pixels more than a level apart from OpenGL's; it still does each level's
// bilinear lookup, from its cache and its in-memory pyramid.
glm::vec3 OiioTextureBackend::sample(int texture, const TextureFootprint& f) const {
    const OiioTextureBackend& s = *this;
    const OpenTexture& open = s.textures[std::size_t(texture)];
    const glm::vec2 texels(open.width, open.height);
    const float rho = std::max(glm::length(f.dx * texels), glm::length(f.dy * texels));
    float lod = rho > 0.0f ? std::log2(rho) : 0.0f;
    if (!(lod > 0.0f)) lod = 0.0f;  // also NaN from a degenerate footprint
    lod = std::min(lod, float(open.coarsest));
    const int level = int(std::floor(lod));
    const float blend = lod - float(level);
    OIIO::TextureSystem::Perthread* thread = s.system->get_perthread_info();
    // One level's bilinear lookup: a footprint of 3/4 of that level's texel makes OpenImageIO's
    // one-level mode take exactly that level. OpenImageIO's t runs down the image, a mesh's v up.
    auto lookup = [&](int at) {
        OIIO::TextureOpt options = open.options;  // texture() may write to it
        const float scale = 0.75f * std::ldexp(1.0f, at);
        float rgb[3] = {0.0f, 0.0f, 0.0f};
        s.system->texture(open.handle, thread, options, f.uv.x, 1.0f - f.uv.y, scale / open.width, 0.0f, 0.0f, scale / open.height, 3, rgb);
        return glm::vec3(rgb[0], rgb[1], rgb[2]);
    };
    glm::vec3 colour = lookup(level);
    if (blend > 0.0f && level < open.coarsest) colour = colour * (1.0f - blend) + lookup(level + 1) * blend;
    if (open.linear) colour = glm::vec3(srgbEncoded(colour.r), srgbEncoded(colour.g), srgbEncoded(colour.b));
    return colour;
}

}  // namespace

std::unique_ptr<TextureBackend> createOiioTextureBackend() { return std::make_unique<OiioTextureBackend>(); }

}  // namespace celray
