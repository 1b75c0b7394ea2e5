// TextureSampler and readTextureImage: the file checks, PNG through libspng, every other format
// through the image module (loaded only then), the pyramids (texture_pyramid.cpp).
#include "toon/image/texture_sampler.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <tuple>
#include <utility>

#include <celray/error.hpp>
#include "toon/base/input_file.hpp"
#include "toon/image/image_library.hpp"
#include "toon/image/png_bytes.hpp"
#include "toon/image/texture_pyramid.hpp"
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

// A 16-bit PNG texture is decoded once through libspng before OpenImageIO reads it. OpenImageIO's PNG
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

// The PNG bytes of a texture whose channels have at most 8 bits (what libspng decodes to 8 bits
// without loss); false for another format or a 16-bit PNG, which the image module reads.
bool eightBitPngBytes(const TextureRef& texture, std::vector<std::uint8_t>& bytes) {
    if (texture.encoded) {
        if (!bytesStartAsPng(*texture.encoded)) return false;
        bytes.assign(texture.encoded->begin(), texture.encoded->end());
    } else {
        if (!startsAsPng(texture.path)) return false;
        const std::string file = readTextFile(texture.path, "texture");
        bytes.assign(file.begin(), file.end());
    }
    // The IHDR chunk comes first: its bit depth is byte 24 (after the signature, the chunk's
    // length and type, the width and the height). A file too short to say goes to libspng, which
    // names what is wrong with it.
    return bytes.size() < 25 || bytes[24] <= 8;
}

// The libspng image as TextureImage holds it: RGBA rows bottom first, grey (and grey + alpha) in
// all three channels, alpha 255 (textures are opaque), as the image module's reader gives them.
TextureImage textureFromPng(const Image8& image) {
    TextureImage out;
    out.width = image.width;
    out.height = image.height;
    const std::size_t w = std::size_t(image.width), h = std::size_t(image.height), channels = std::size_t(image.channels);
    out.bytes.resize(4 * w * h);
    for (std::size_t y = 0; y < h; ++y) {
        const std::uint8_t* row = &image.pixels[(h - 1 - y) * w * channels];
        for (std::size_t x = 0; x < w; ++x) {
            const std::uint8_t* p = row + x * channels;
            std::uint8_t* q = &out.bytes[4 * (y * w + x)];
            q[0] = p[0];
            q[1] = channels >= 3 ? p[1] : p[0];
            q[2] = channels >= 3 ? p[2] : p[0];
            q[3] = 255;
        }
    }
    return out;
}

}  // namespace

struct TextureSampler::Impl {
    struct Entry {
        std::shared_ptr<const TexturePyramid> pyramid;
        TextureLookup lookup;
    };
    std::vector<Entry> entries;
    // One pyramid per image (path, embedded bytes), shared by its wrap modes and filters.
    std::map<std::pair<std::string, const void*>, std::shared_ptr<const TexturePyramid>> pyramids;
    std::map<std::tuple<std::string, const void*, TextureWrap, TextureWrap, TextureFilter, int>, int> indexOf;
    std::mutex mutex;  // add() only
};

TextureSampler::TextureSampler() : impl_(std::make_unique<Impl>()) {}
TextureSampler::~TextureSampler() = default;

int TextureSampler::add(const TextureRef& texture) {
    TextureLookup lookup;
    lookup.wrapS = texture.wrapS;
    lookup.wrapT = texture.wrapT;
    lookup.filter = texture.filter;
    lookup.maxAnisotropy = texture.filter == TextureFilter::Anisotropic ? std::min(std::max(texture.maxAnisotropy, 1), 16) : 1;
    const std::pair<std::string, const void*> image(texture.path, texture.encoded.get());
    const auto key = std::make_tuple(image.first, image.second, lookup.wrapS, lookup.wrapT, lookup.filter, lookup.maxAnisotropy);
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (const auto it = impl_->indexOf.find(key); it != impl_->indexOf.end()) return it->second;
    std::shared_ptr<const TexturePyramid>& pyramid = impl_->pyramids[image];
    if (!pyramid) pyramid = std::make_shared<const TexturePyramid>(readTextureImage(texture));
    impl_->entries.push_back(Impl::Entry{pyramid, lookup});
    const int index = int(impl_->entries.size()) - 1;
    impl_->indexOf.emplace(key, index);
    return index;
}

// Only called with an index add() returned.
glm::vec3 TextureSampler::sample(int texture, const TextureFootprint& footprint) const {
    const Impl::Entry& entry = impl_->entries[std::size_t(texture)];
    return entry.pyramid->sample(footprint, entry.lookup);
}

std::size_t TextureSampler::size() const { return impl_->entries.size(); }

TextureImage readTextureImage(const TextureRef& texture) {
    if (!texture.encoded) checkTextureFile(texture.path);
    std::vector<std::uint8_t> png;
    if (eightBitPngBytes(texture, png)) {
        // libspng checks the claimed size against celray's limits and the file's bytes before it
        // allocates, and decodes every row (a short or corrupt file is refused here).
        std::string reason;
        const Image8 image = decodePng(png, reason);
        if (!reason.empty()) throw fileError(texture.path, "cannot read the texture: " + reason);
        return textureFromPng(image);
    }
    checkPngTexture(texture);
    TextureImage image;
    const std::string reason = imageLibrary(texture.path).readTextureImage(texture, image);
    if (!reason.empty()) throw fileError(texture.path, reason);
    return image;
}

}  // namespace celray
