#pragma once
// What a render produces inside celray: the image plus, for the comparison tools, the record of the
// sample nearest each pixel centre.
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <celray/image.hpp>
#include "toon/base/default_init_allocator.hpp"
#include "toon/shading/toon_shading.hpp"

namespace celray {

constexpr std::uint32_t kNoHit = std::numeric_limits<std::uint32_t>::max();

struct PixelRecord {
    std::uint32_t object = kNoHit;     // index into Scene::objects
    std::uint32_t primitive = kNoHit;  // triangle index within the object's mesh
    float intensity = 0.0f;
    float facing = 0.0f;
    float intensityUnshadowed = 0.0f;  // what intensity would be without the shadow test
    // The window-space depth the raster would compute for this hit: projection * view, NDC z mapped
    // to [0, 1] as glDepthRange(0, 1) does; 1 (a cleared depth buffer) where nothing was hit. It
    // lets the comparison tell z-fighting from a real disagreement.
    float depth = 1.0f;
    ToonBand band = ToonBand::Low;
    bool silhouette = false;
    bool shadowed = false;
    bool textured = false;  // the diffuse colour came from a texture (the comparison's "texture" class)
    bool occluded = false;  // stepped ambient occlusion darkened it (toon.ao: the comparison's trace-only class)
    bool reflected = false;  // a mirror's or glass's bounces gave part of its colour (another trace-only class)
};

// Trivial (no member initialisers), so a plane of them can be allocated without being filled:
// the tiles write every pixel's. kNoLineHit is the background's.
struct LineHit {
    std::uint32_t object;     // kNoHit: background
    std::uint32_t primitive;
    float t;                  // the ray's hit distance, in the ray's own units
    std::uint32_t normal;     // the geometric normal, world space, octahedral code
};
constexpr LineHit kNoLineHit{kNoHit, kNoHit, 0.0f, 0u};

// The colour image is a private base: its members read as the framebuffer's own (width, color,
// at()), but a Framebuffer never converts to an Image by itself, so none is sliced on the way out
// (a copy that silently drops the records). image() lends the colour image; takeImage() moves it out.
struct Framebuffer : private Image {
    using Image::at;
    using Image::color;
    using Image::height;
    using Image::index;
    using Image::width;

    std::vector<PixelRecord> records;  // empty unless requested
    // Feature lines, per pixel, empty when the scene draws none: how much of the pixel the line
    // covers (0-1, already composited into color) and which kind of line it is (a LineKind bit).
    std::vector<float> lineStrength;
    // Each pixel-centre sample's hit as the feature-line pass starts from it (half the records'
    // size). Empty unless that pass needs it. Allocated unfilled: every render writes it in full.
    std::vector<LineHit, DefaultInitAllocator<LineHit>> lineHits;
    std::vector<std::uint8_t> lineKind;

    Framebuffer() = default;
    Framebuffer(int w, int h, bool withRecords)
        : Image(w, h), records(withRecords ? std::size_t(w) * std::size_t(h) : 0) {}

    const Image& image() const { return *this; }
    // The colour image alone (what render() returns); the framebuffer's colour is left empty.
    Image takeImage() { return Image(std::move(static_cast<Image&>(*this))); }
};

}  // namespace celray
